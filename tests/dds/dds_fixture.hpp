#pragma once
// A private DDS domain on loopback for one test process: CycloneDDS is told to use only `lo`,
// without multicast, finding its peers by unicast on 127.0.0.1 (as CI machines often have no
// multicast route), and the domain id is drawn from the process id so that tests run in parallel
// by ctest do not meet.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace dds_test {

inline const char* kLoopbackConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>30</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "</Discovery></Domain></CycloneDDS>";

inline void use_loopback() { ::setenv("CYCLONEDDS_URI", kLoopbackConfig, 1); }

// 1..230, from the process id.
inline int private_domain() { return 1 + static_cast<int>(::getpid() % 230); }

}  // namespace dds_test
