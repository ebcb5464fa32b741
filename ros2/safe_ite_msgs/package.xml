<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>safe_ite_msgs</name>
  <version>0.2.0</version>
  <description>The trial messages of safe-ite's DDS robot link (safe-ite adapt --robot-mode dds).</description>
  <maintainer email="safe-ite@users.noreply.github.com">safe-ite developers</maintainer>
  <license>not-yet-chosen (as safe-ite: cmake/debian/copyright)</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
