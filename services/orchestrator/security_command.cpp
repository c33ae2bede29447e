#include "security_command.hpp"

#include <iostream>
#include <stdexcept>

#include "landsim/dds/security.hpp"
#include "usage_error.hpp"

namespace landsim::orchestrator {

CLI::App* add_security_permissions_command(CLI::App& app, SecurityPermissionsOptions& o) {
  auto* cmd = app.add_subcommand("security-permissions",
                                 "print an identity's DDS Security permissions from the topology (docs/security.md)");
  cmd->add_flag("--list", o.list, "print the identities a certificates folder holds, one a line");
  cmd->add_option("identity", o.identity, "a role (plant, …) or 'consumer'");
  cmd->add_option("--subject", o.subject, "the subject of the identity's certificate, RFC 2253 (CN=landsim-plant)");
  cmd->add_option("--not-before", o.not_before, "valid from, UTC (2026-12-16T17:00:00)");
  cmd->add_option("--not-after", o.not_after, "valid until, UTC");
  return cmd;
}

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
