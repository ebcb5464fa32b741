// ROS 2's name mangling (ROS 2 design article "Topic and Service name mapping to DDS"): the names
// our IDL compiles to are the ones a ROS 2 node of package safe_ite_msgs would use on the wire.
#include <gtest/gtest.h>

#include "safeite/core/error.hpp"
#include "safeite/dds/link.hpp"
#include "safeite/dds/names.hpp"

using namespace safeite;
using namespace safeite::dds;

TEST(DdsNames, TopicsTakeRosTwosPrefix) {
  EXPECT_EQ(dds_topic_name(kRequestTopic), "rt/safe_ite/trial_request");
  EXPECT_EQ(dds_topic_name(kResultTopic), "rt/safe_ite/trial_result");
  // Unitree's topics, as a ROS 2 node sees them.
  EXPECT_EQ(dds_topic_name("/lowstate"), "rt/lowstate");
}

TEST(DdsNames, TypesFollowRosidlsDdsIdl) {
  // The mapping ROS 2 itself uses for std_msgs/msg/String.
  EXPECT_EQ(dds_type_name("std_msgs", "String"), "std_msgs::msg::dds_::String_");
  EXPECT_EQ(dds_type_name(kMessagePackage, kRequestType), "safe_ite_msgs::msg::dds_::TrialRequest_");
  // What idlc compiled from idl/safe_ite_msgs.idl: the same names.
  EXPECT_EQ(Link::request_type_name(), dds_type_name(kMessagePackage, kRequestType));
  EXPECT_EQ(Link::result_type_name(), dds_type_name(kMessagePackage, kResultType));
}

TEST(DdsNames, InvalidRosNamesAreRefusedWithTheRule) {
  const struct {
    const char* name;
    const char* rule;
  } cases[] = {{"", "empty"},
               {"safe_ite/x", "does not start with '/'"},
               {"/safe_ite/", "ends with '/'"},
               {"/", "no token"},
               {"/a//b", "empty token"},
               {"/a__b", "repeated underscore"},
               {"/a-b", "holds '-'"},
               {"/1abc", "starts with a digit"},
               {"/a/2b", "starts with a digit"}};
  for (const auto& c : cases) {
    EXPECT_NE(ros2_topic_name_problem(c.name).find(c.rule), std::string::npos) << c.name;
    EXPECT_THROW(dds_topic_name(c.name), InvalidArgument) << c.name;
  }
  EXPECT_EQ(ros2_topic_name_problem("/a1/b_2/c"), "");
  EXPECT_THROW(dds_type_name("SafeIte", "TrialRequest"), InvalidArgument);
  EXPECT_THROW(dds_type_name("safe__ite", "TrialRequest"), InvalidArgument);
  EXPECT_THROW(dds_type_name("safe_ite_msgs", "trialRequest"), InvalidArgument);
  EXPECT_THROW(dds_type_name("safe_ite_msgs", "Trial_Request"), InvalidArgument);
}
