#include "calibration/report/report_least_squares.hpp"

#include <cmath>
#include <string>

#include "calibration/report/svg_plot.hpp"

namespace demcal::calibration {

namespace {

using nlohmann::json;

std::string error_cell(const json& result, const char* key, const std::string& name) {
  if (!result.contains(key) || !result[key].contains(name)) return "<td class=\"num\">–</td>";
  return "<td class=\"num\">&plusmn;&nbsp;" + short_number(result[key][name].get<double>()) + "</td>";
}

}  // namespace

void least_squares_section(std::ostringstream& o, const db::Store& store) {
  std::ostringstream table;
  int fits = 0;
  for (const db::OptimizerRunRecord& run : store.optimizer_runs()) {
    if (run.method != "ceres" || !run.result.contains("best")) continue;
    ++fits;
    const json& r = run.result;
    const std::string scatter = r.contains("residual_variance")
                                    ? short_number(std::sqrt(r["residual_variance"].get<double>())) + " over " +
                                          std::to_string(r["degrees_of_freedom"].get<int>()) + " d.o.f."
                                    : "–";
    const std::string packings = r.contains("packing_replicates") ? std::to_string(r["packing_replicates"].get<int>()) : "–";
    for (const auto& [name, value] : r["best"].items()) {
      table << "<tr><td>" << html_escape(run.normal + " + " + run.tangential + " + " + run.adhesion + " + " + run.rolling)
            << "</td><td>" << html_escape(run.status) << "</td><td class=\"num\">" << run.evaluations << "</td><td>"
            << html_escape(name) << "</td><td class=\"num\">" << short_number(value.get<double>()) << "</td>"
            << error_cell(r, "standard_errors", name) << error_cell(r, "standard_errors_from_scatter", name)
            << "<td class=\"num\">" << scatter << "</td>" << error_cell(r, "standard_errors_one_packing", name)
            << "<td class=\"num\">" << packings << "</td></tr>";
    }
    if (r.contains("uncertainty"))
      table << "<tr><td colspan=\"10\" class=\"note\">" << html_escape(r["uncertainty"].get<std::string>()) << "</td></tr>";
  }
  if (fits == 0) return;
  o << "<h2>Least-squares fits</h2><p class=\"note\">Ceres' estimate of each range parameter with three standard "
       "errors. <em>Tolerance</em>: each target's tolerance taken as its measurement's standard deviation. "
       "<em>Scaled</em>: the same scaled by the residuals' scatter at the solution (s, in tolerances; independent "
       "targets assumed). <em>One packing</em>: how far one packing alone moves the estimate, from the replicates "
       "at the solution; the mean of R replicates carries 1/&radic;R of it, a target computed on one packing all "
       "of it. Where a packing moves every target the same way, only the last one is right.</p>"
    << "<table id=\"least-squares\"><tr><th>combination</th><th>status</th><th>evaluations</th><th>parameter</th>"
       "<th>value</th><th>&plusmn; tolerance</th><th>&plusmn; scaled</th><th>s</th><th>&plusmn; one packing</th>"
       "<th>replicates</th></tr>"
    << table.str() << "</table>";
}

}  // namespace demcal::calibration
