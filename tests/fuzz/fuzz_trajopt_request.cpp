// libFuzzer: landsim-trajopt's request checks (services/trajopt/request_checks.hpp) on any request. The input is
// text: the kind on the first line, then `name=value` lines (the named parameters, in order, strtod's numbers:
// nan, inf, 1e308 and hex included) and `data=value` lines (identify_criterion's record). A checked problem, a
// RequestError or the guidance library's std::invalid_argument (answered as an error reply) are the only answers. ship_guidance is also solved and sampled as the receiving loop does, so a
// request that holds the loop (issue 12: bank_limit 1.5707963, 22 s) is a timeout here.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "landsim/guidance/program_simulation.hpp"
#include "request_checks.hpp"

using namespace landsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(bytes), size));
  std::string kind;
  std::getline(in, kind);
  std::vector<std::string> names;
  std::vector<double> values, data;
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const double v = std::strtod(line.c_str() + eq + 1, nullptr);
    if (line.compare(0, eq, "data") == 0) data.push_back(v);
    else names.push_back(line.substr(0, eq)), values.push_back(v);
  }
  try {
    trajopt::NamedParameters p(kind, names, values);
    if (kind == "ship_guidance") {
      const trajopt::ShipGuidanceRequest r = trajopt::check_ship_guidance(p);
      const guidance::NormalisedProblem n = guidance::normalise(r.problem);
      const guidance::BankProgram program = guidance::min_time_program(n);
      if (program.found && r.samples > 0 && program.total_time > 0)
        (void)guidance::simulate_program(n, program, program.total_time / r.samples);
    } else if (kind == "glideslope_capture") {
      (void)trajopt::check_glideslope_capture(p);
    } else if (kind == "identify_criterion") {
      (void)trajopt::check_identify_criterion(p, data);
    }
  } catch (const trajopt::RequestError&) {
  } catch (const std::invalid_argument&) {  // the guidance library's refusal of a search too long: an error reply too
  }
  return 0;
}
