// Filling a reply (idl/optimization.idl): the request's identity, status and named results.
#include "reply.hpp"

namespace landsim::trajopt {

Reply reply_to(const Request& q, const std::string& status, const std::string& message) {
  Reply r;
  r.request_id(q.request_id());
  r.requester(q.requester());
  r.kind(q.kind());
  r.status(status);
  r.message(message.substr(0, 512));
  return r;
}

void add_results(Reply& r, const std::vector<std::pair<std::string, double>>& results) {
  for (const auto& [name, value] : results) {
    r.result_names().push_back(name.substr(0, 32));
    r.result_values().push_back(value);
  }
}

}  // namespace landsim::trajopt
