# safeite::dds, the DDS link to a robot (docs/ros2.md): safe-ite's trial messages as ROS 2 would
# name them, the DdsRobot behind --robot-mode dds and the serving loop of `serve-robot --dds`.
# CycloneDDS is opened at run time (link.cpp), so only its headers and idlc are needed to build,
# and nothing links libddsc: the .deb recommends it instead of depending on it.
set(_idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/safe_ite_msgs.idl)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${_gen}/safe_ite_msgs.c ${_gen}/safe_ite_msgs.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_gen}
  COMMAND ${SAFEITE_IDLC} -o ${_gen} ${_idl}
  DEPENDS ${_idl}
  COMMENT "idlc: safe_ite_msgs.idl"
  VERBATIM)
set_source_files_properties(${_gen}/safe_ite_msgs.c PROPERTIES LANGUAGE C SKIP_LINTING ON)

safeite_add_library(NAME dds
  SOURCES
    names.cpp
    link.cpp
    dds_robot.cpp
    serve.cpp
    ${_gen}/safe_ite_msgs.c
  DEPS safeite::ite_robot
  PRIVATE_DEPS ${CMAKE_DL_LIBS})
target_include_directories(safeite_dds PRIVATE ${_gen} ${SAFEITE_DDS_INCLUDE_DIRS})
set_property(TARGET safeite_dds APPEND PROPERTY SAFEITE_RUNTIME_DEPENDS CycloneDDS)
