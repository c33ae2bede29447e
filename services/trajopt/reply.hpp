#pragma once
// Filling a reply (idl/optimization.idl): the request's identity, status and named results — for the service's
// answers and for the reply codecs of the client library (desired_trajectory_reply.hpp).
#include <string>
#include <utility>
#include <vector>

#include "optimization.h"

namespace landsim::trajopt {

using Request = landsim::msg::OptimizationRequest;
using Reply = landsim::msg::OptimizationReply;

// A reply to q: its id, requester and kind, the status ("ok", "error", "progress") and a message.
Reply reply_to(const Request& q, const std::string& status, const std::string& message = "");
// Named figures of the answer (result_names/result_values).
void add_results(Reply& r, const std::vector<std::pair<std::string, double>>& results);

}  // namespace landsim::trajopt
