#pragma once
// `landsim security-permissions IDENTITY --subject DN --not-before T --not-after T`: the permissions document of an
// identity of a secure run, generated from the topology's table (docs/security.md); `--list`: the identities, one a
// line. deploy/make-certificates signs what this prints, so the permissions are never a hand-written copy.
#include <CLI/CLI.hpp>

#include <string>

namespace landsim::orchestrator {

struct SecurityPermissionsOptions {
  bool list = false;
  std::string identity;    // a role ("plant") or "consumer"
  std::string subject;     // the identity certificate's subject, RFC 2253 ("CN=landsim-plant")
  std::string not_before;  // validity, UTC "2026-12-16T17:00:00"
  std::string not_after;
};

CLI::App* add_security_permissions_command(CLI::App& app, SecurityPermissionsOptions& o);
// Prints the document (or the list); 0, or 2 with a message for an unknown identity or a missing option.
int security_permissions(const SecurityPermissionsOptions& o);

}  // namespace landsim::orchestrator
