#include "calibration/report/report_conditions.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/analysis/condition_analysis.hpp"
#include "calibration/report/svg_plot.hpp"
#include "calibration/study/study.hpp"

namespace demcal::calibration {

void conditions_section(std::ostringstream& o, const db::Store& store) {
  const std::vector<ConditionRelation> relations = analyze_conditions(store);
  if (relations.empty()) return;
  o << "<h2>Conditions</h2><p class=\"note\">Each condition's own calibration: its best point by its own targets "
       "alone, and the value that point gives the parameter there (for a parameter with a relation, the relation's "
       "value at that condition). Lines: the relations fitted through those values by least squares, the two "
       "curves in the linear fit's colour bounding its 95 % confidence band (Student's t over conditions minus "
       "coefficients), and the study's own relation where it calibrated one over all conditions at once. "
       "<code>demcal analyze DB --conditions</code> prints the same.</p>";
  for (const ConditionRelation& r : relations) {
    std::vector<PlotSeries> series;
    PlotSeries dots{"each condition's best point", {}, {}, palette_color(0)};
    for (const ConditionBest& b : r.best) {
      dots.x.push_back(b.x);
      dots.y.push_back(b.value);
      dots.point_labels.push_back(b.condition);
    }
    series.push_back(dots);
    if (dots.x.empty()) continue;
    const auto [lo, hi] = std::minmax_element(dots.x.begin(), dots.x.end());
    const double span = *hi - *lo > 0 ? *hi - *lo : std::abs(*lo) + 1.0;
    int k = 1;
    for (const RelationFit& f : r.fits) {
      if (!f.fitted) continue;
      PlotSeries line{f.form + ": " + relation_text(f, r.of), {}, {}, palette_color(k++)};
      line.line = true;
      PlotSeries upper{"", {}, {}, line.color}, lower{"", {}, {}, line.color};  // the legend lists the upper
      upper.line = lower.line = true;
      for (int i = 0; i <= 40; ++i) {
        const double x = *lo - 0.05 * span + 1.1 * span * i / 40.0;
        if (f.form == "power" && !(x > 0)) continue;
        line.x.push_back(x);
        line.y.push_back(f.value(x));
        const double band = f.band_95(x);
        if (f.form == "linear" && std::isfinite(band)) {
          upper.x.push_back(x), upper.y.push_back(f.value(x) + band);
          lower.x.push_back(x), lower.y.push_back(f.value(x) - band);
        }
      }
      series.push_back(line);
      if (!upper.x.empty()) {
        upper.label = "linear 95 % band";
        series.push_back(upper);
        series.push_back(lower);
      }
    }
    if (!r.joint_form.empty()) {
      // The study's own relation, calibrated over every condition at once.
      Relation joint{r.joint_form, r.of};
      PlotSeries line{"joint " + r.joint_form + " (the study's best point)", {}, {}, palette_color(k++)};
      line.line = true;
      if (joint.coefficients(r.joint_form).size() == r.joint_coefficients.size())
        for (int i = 0; i <= 40; ++i) {
          const double x = *lo - 0.05 * span + 1.1 * span * i / 40.0;
          line.x.push_back(x);
          line.y.push_back(joint.value(r.joint_coefficients, x));
        }
      series.push_back(line);
    }
    o << "<h3>" << html_escape(r.combination + ": " + r.parameter + " against " + r.of) << "</h3>";
    PlotSpec spec{r.parameter + " per condition (" + r.study + ")", r.of, r.parameter};
    spec.width = 560;
    spec.legend = false;
    o << svg_plot(spec, series);
    std::vector<PlotSeries> legend;
    for (const PlotSeries& p : series)
      if (!p.label.empty()) legend.push_back(p);
    o << html_legend(legend);
    o << "<table><tr><th>form</th><th>relation</th><th>standard errors</th><th>residual sd</th></tr>";
    for (const RelationFit& f : r.fits) {
      std::string se;
      for (double s : f.standard_errors) se += (se.empty() ? "" : ", ") + short_number(s);
      o << "<tr><td>" << html_escape(f.form) << "</td><td>" << html_escape(f.fitted ? relation_text(f, r.of) : f.note)
        << "</td><td>" << (se.empty() ? html_escape(f.fitted ? f.note : "") : se) << "</td><td class=\"num\">"
        << (f.dof > 0 ? short_number(f.residual_sd) : "–") << "</td></tr>";
    }
    if (!r.joint_form.empty()) {
      std::string c;
      for (const auto& [name, v] : r.joint_coefficients) c += (c.empty() ? "" : ", ") + name + " = " + short_number(v);
      o << "<tr><td>" << html_escape(r.joint_form) << " (joint)</td><td>" << html_escape(c)
        << "</td><td colspan=\"2\">the study's own relation at its best point by all targets</td></tr>";
    }
    o << "</table>";
    if (!r.note.empty()) o << "<p class=\"note\">" << html_escape(r.note) << "</p>";
  }
}

}  // namespace demcal::calibration
