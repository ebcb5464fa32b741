# The DDS link (safeite::dds): ROS 2 names, and DdsRobot against the serving loop and against
# misbehaving peers, all on a private DDS domain over loopback in this process (dds_fixture.hpp).
safeite_add_test(NAME test_dds SOURCES test_names.cpp test_dds_robot.cpp LIBS safeite::dds LABELS unit
                 TIMEOUT 120)
