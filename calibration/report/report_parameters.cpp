#include "calibration/report/report_parameters.hpp"

#include <algorithm>

#include "calibration/analysis/parameter_uncertainty.hpp"
#include "calibration/report/svg_plot.hpp"

namespace demcal::calibration {

void calibrated_parameters_section(std::ostringstream& o, const db::Store& store, const std::vector<db::RankingRow>& rows,
                                   const std::vector<db::PointMeasurements>& means, int top) {
  std::ostringstream table;
  int lines = 0;
  const std::vector<db::RankingRow> shown(rows.begin(), rows.begin() + std::min<std::ptrdiff_t>(rows.size(), std::max(top, 0)));
  const std::vector<std::vector<StageUncertainty>> figures = calibrated_parameters(store, shown, means);
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const db::RankingRow& r = shown[k];
    for (const StageUncertainty& s : figures[k])
      for (const ParameterUncertainty& p : s.parameters) {
        std::string notes;
        for (const std::string& n : p.notes) notes += (notes.empty() ? "" : "; ") + n;
        table << "<tr><td>" << r.rank << "</td><td>" << r.point_id << "</td><td>"
              << html_escape(r.normal + " + " + r.tangential + " + " + r.adhesion) << "</td><td>" << html_escape(s.study)
              << "</td><td class=\"num\">" << s.points << "</td><td>" << html_escape(p.name) << "</td><td class=\"num\">"
              << short_number(p.value) << "</td><td class=\"num\">"
              << (p.standard_error ? "&plusmn; " + short_number(*p.standard_error) : "–") << "</td><td class=\"num\">"
              << (p.admissible_low ? short_number(*p.admissible_low) + " – " + short_number(*p.admissible_high) : "–")
              << "</td><td>" << html_escape(notes) << "</td></tr>";
        ++lines;
      }
  }
  o << "<h2>Calibrated parameters</h2>";
  if (lines == 0) {
    o << "<p class=\"note\">No study of the store fitted a parameter (none has range parameters and targets).</p>";
    return;
  }
  o << "<p class=\"note\">Each parameter a study fitted for the ranked point, from a first-order fit of each target's "
       "measurement over that study's points of the combination (log-scaled parameters in their logarithm), the "
       "other parameters held. &plusmn;: the standard error the value targets give it, their measurement's "
       "replicate standard deviation over the fitted slope (the point's own replicates, else the stage's best "
       "point's). In range: the values over which the fitted range targets stay in range, within the "
       "parameter's bounds. Correlations between parameters are not propagated.</p>"
    << "<table id=\"calibrated\"><tr><th>rank</th><th>point</th><th>combination</th><th>fitted in</th><th>points</th>"
       "<th>parameter</th><th>value</th><th>&plusmn; s.e.</th><th>in range</th><th>notes</th></tr>"
    << table.str() << "</table>";
}

}  // namespace demcal::calibration
