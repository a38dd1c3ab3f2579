"""Ways to run a scenario: in process (``inprocess``, its compiled loop ``closed_loop``, a bag of
it ``inprocess_bag``) and through the node graph (``experiment``, the driver of
``run_experiment.sh``)."""
