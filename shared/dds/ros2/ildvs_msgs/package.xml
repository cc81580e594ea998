<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>ildvs_msgs</name>
  <version>0.1.0</version>
  <description>
    Message definitions of ildvs (imitation-learning-based direct visual servoing): the features, command and
    status topics /ildvs/features, /ildvs/command and /ildvs/status. Mirrors ildvs's IDL
    (shared/dds/idl/ildvs_msgs.idl) field for field, so ROS 2 tools can echo and record a running ildvs system.
  </description>
  <maintainer email="ildvs@example.invalid">ildvs maintainers</maintainer>
  <license>MIT</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
