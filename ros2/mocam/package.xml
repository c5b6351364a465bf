<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>mocam</name>
  <version>0.1.0</version>
  <description>
    The ROS 2 messages of mocam (motion camouflage for robot teams): the scenario, robot states,
    run control and process status a mocam run publishes, field for field as mocam's own wire
    types (idl/mocam.idl), so that ros2 topic echo and ros2 bag record read a run.
  </description>
  <maintainer email="mocam@localhost">mocam</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
