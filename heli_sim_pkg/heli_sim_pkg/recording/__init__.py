"""The rosbag2 library (``bag``): the recorded topics, the split bag writer, coverage, recovery.
The ``recorder`` node (``nodes/recorder_node.py``) is its thin shell."""
