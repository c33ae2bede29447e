#pragma once
// DDS Security (docs/security.md, issue 12): Fast DDS's built-in plugins — PKI-DH authentication, access control
// with the signed governance and permissions, AES-GCM — for a participant, with the files deploy/make-certificates
// makes in a folder; and each identity's permissions, generated from the topology's one table (topology.hpp).
#include <string>
#include <utility>
#include <vector>

#include "landsim/dds/topology.hpp"

namespace landsim::dds {

// Who a participant is in a secure run: the folder made by deploy/make-certificates and the identity whose
// certificate it presents (a role's name, or an external one of identities()). An empty dir: no security.
struct Security {
  std::string dir;
  std::string identity;
};

// The identities of a folder: every role of the table, then the external "consumer" (reads every topic, writes none).
std::vector<std::string> identities();

// The topics `identity` may write (or read): its role's rows of the table in any run; the consumer reads them all.
// std::invalid_argument for a name that is no identity.
std::vector<std::string> allowed_topics(const std::string& identity, Direction d);

// The permissions document (OMG DDS Security 1.1 §9.4.1.3) of `identity`, whose certificate's subject is `subject`
// ("CN=landsim-plant"), valid from `not_before` to `not_after` (UTC, "2026-12-16T17:00:00"), on domains 0…230 (every
// domain a run reserves; Cyclone DDS refuses an id above 230), in every partition; everything not allowed is denied.
std::string permissions_xml(const std::string& identity, const std::string& subject, const std::string& not_before,
                            const std::string& not_after);

// A file of the folder: "ca.cert.pem", "governance.p7s" (shared), or an identity's "cert.pem", "key.pem",
// "permissions.p7s", "cyclone.xml" (dir/<identity>/).
std::string security_file(const Security& s, const std::string& file);

// The participant properties (dds.sec.*) that load Fast DDS's built-in plugins with the identity's files; throws
// std::runtime_error naming the first file of the folder that is missing.
std::vector<std::pair<std::string, std::string>> security_properties(const Security& s);

}  // namespace landsim::dds
