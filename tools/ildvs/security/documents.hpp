// The XML of a set-up's governance and permissions documents (OMG DDS Security 1.1 builtin access control),
// before the CA signs them. Pure text generation: pki.hpp signs, init.cpp writes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "dds/security.hpp"

namespace ildvs::tools::security {

// How samples are protected on the wire: SIGN (integrity and origin, readable) or ENCRYPT (also secret).
enum class Protection { sign, encrypt };
const char* protection_kind(Protection p);  // "SIGN", "ENCRYPT"

// Every domain a secured ildvs may use (0..230: Cyclone's access control refuses higher ids; dds/settings.cpp
// says so), so tests on their own domains and the robot on domain_id share one set-up. Unauthenticated
// participants refused, join access control on, discovery and liveliness protected; rtps, metadata and data
// protection at `p` on every topic.
std::string governance_xml(Protection p);

struct Rights {
  std::vector<std::string> publish;  // DDS topic names, "rt/ildvs/..."
  std::vector<std::string> subscribe;
};
// The rights of each role (dds/security.hpp), with the topic names of shared/dds/topics.cpp. With
// `simulation` (a simulated cell: ildvs demo, perception-sim, the tests) perception may also read status,
// since a simulated camera renders its images from the robot's pose, and the operator may also read features,
// which ildvs demo plots. Cyclone 0.10.2 gives a process one identity (a second participant with another
// identity gets the first one's rights), so the pose cannot be read as the observer instead.
Rights rights_of(dds::Role role, bool simulation);

// One grant for `subject` (e.g. "CN=operator"), valid in [not_before, not_after] (Unix seconds), allowing
// `rights` on every ildvs domain and denying everything else.
std::string permissions_xml(const std::string& grant_name, const std::string& subject, const Rights& rights,
                            std::int64_t not_before_unix, std::int64_t not_after_unix);

// `unix_seconds` in UTC with a strftime format ("%Y-%m-%dT%H:%M:%S" in the documents).
std::string utc_text(std::int64_t unix_seconds, const char* format);

// The subject_name of every grant in a permissions document (to check that a role has its grant).
std::vector<std::string> grant_subjects(const std::string& permissions_xml);

}  // namespace ildvs::tools::security
