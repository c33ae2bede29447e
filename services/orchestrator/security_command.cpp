#include "security_command.hpp"

#include <iostream>
#include <stdexcept>

#include "landsim/dds/security.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

int security_permissions(const SecurityPermissionsOptions& o) {
  if (o.list) {
    for (const auto& id : landsim::dds::identities()) std::cout << id << "\n";
    return 0;
  }
  if (o.identity.empty() || o.subject.empty() || o.not_before.empty() || o.not_after.empty())
    throw UsageError("security-permissions: needs IDENTITY, --subject, --not-before and --not-after (or --list)");
  try {
    std::cout << landsim::dds::permissions_xml(o.identity, o.subject, o.not_before, o.not_after);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("security-permissions: ") + e.what());
  }
  return 0;
}

}  // namespace landsim::orchestrator
