<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>feso_smc_controller_pkg</name>
  <version>0.1.0</version>
  <description>FESO-SMC and SMC flight controllers (fuzzy extended state observer with sliding-mode control): pure-Python core and the position/attitude controller nodes.</description>
  <maintainer email="maintainers@heli-feso-smc.dev">Heli FESO-SMC maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>interfaces_pkg</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
