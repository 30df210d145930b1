// The report's figures from known data (wvbi/report/report_figures.hpp) and the page's HTML
// checks: bands of ±1σ where the data have them, thinning that keeps every peak, unique ids.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "external_tools.hpp"
#include "wvbi/report/report_figures.hpp"
#include "wvbi/study/html_report.hpp"

using namespace wvbi;
using namespace wvbi::report;

BOOST_AUTO_TEST_SUITE(report_figures)

BOOST_AUTO_TEST_CASE(thinning_keeps_every_bucket_extreme_in_order) {
  std::vector<double> x, y;
  for (int i = 0; i < 10000; ++i) {
    x.push_back(i);
    y.push_back(std::sin(0.01 * i));
  }
  y[4321] = 7.0;  // a spike between samples
  y[777] = -5.0;
  thin_for_plot(x, y, 100);
  BOOST_TEST(x.size() <= 200u);
  BOOST_TEST(std::is_sorted(x.begin(), x.end()));
  BOOST_TEST(*std::max_element(y.begin(), y.end()) == 7.0);
  BOOST_TEST(*std::min_element(y.begin(), y.end()) == -5.0);
  std::vector<double> sx = {1, 2, 3}, sy = {3, 2, 1};
  thin_for_plot(sx, sy, 100);  // short: untouched
  BOOST_TEST(sx.size() == 3u);
}

BOOST_AUTO_TEST_CASE(risk_figure_has_a_band_per_ratio_and_the_crossings_as_points) {
  std::vector<study::CrossingPeaks> c;
  for (double beta : {45.0, 90.0})
    for (long r = 0; r < 3; ++r) {
      study::CrossingPeaks p;
      p.beta_deg = beta;
      p.record = r;
      p.peak = {0.1 * static_cast<double>(r + 1), 0.2 + 0.01 * static_cast<double>(r), 0.3 + beta / 1000};
      c.push_back(p);
    }
  const auto by = study::statistics_by_angle(c);
  const plot::Figure f = risk_figure(by, c);
  BOOST_TEST(f.series.size() == 6u);
  for (int k = 0; k < 3; ++k) {
    const auto& s = f.series[static_cast<std::size_t>(k)];
    BOOST_TEST(s.y_low.size() == 2u);
    // mean ± the sample standard deviation of 0.1, 0.2, 0.3 (= 0.1) for η_o
    if (k == 0) {
      BOOST_TEST(std::abs(s.y[0] - 0.2) < 1e-12);
      BOOST_TEST(std::abs(s.y_high[0] - 0.3) < 1e-12);
      BOOST_TEST(std::abs(s.y_low[0] - 0.1) < 1e-12);
    }
    BOOST_TEST(f.series[static_cast<std::size_t>(3 + k)].x.size() == 6u);
  }
}

BOOST_AUTO_TEST_CASE(deck_peaks_draw_a_band_only_for_several_runs) {
  DeckPeaks one{45, 1, {0, 10, 20}, {0.1, 0.2, 0.1}, {0, 0, 0}};
  DeckPeaks three{90, 3, {0, 10, 20}, {0.2, 0.4, 0.2}, {0.01, 0.02, 0.01}};
  const plot::Figure f = deck_peak_figure({one, three}, "p");
  BOOST_TEST(f.series[0].y_low.empty());
  BOOST_TEST(f.series[1].y_low.size() == 3u);
  BOOST_TEST(std::abs(f.series[1].y_high[1] - 0.42) < 1e-12);
  BOOST_CHECK_THROW(deck_peak_figure({one}, "alpha"), std::invalid_argument);
  BOOST_CHECK_THROW(deck_peak_figure({}, "p"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(two_figures_in_one_page_have_unique_element_ids,
                     *boost::unit_test::precondition(wvbi::test::needs_tools({"gnuplot"}, "gnuplot-nox"))) {
  DeckPeaks d{45, 2, {0, 10, 20}, {0.1, 0.2, 0.1}, {0.01, 0.02, 0.01}};
  study::HtmlReport page;
  study::HtmlSection s;
  s.title = "deck";
  s.figures.push_back({"fig-a", "a", plot::render_svg(deck_peak_figure({d}, "p"))});
  s.figures.push_back({"fig-b", "b", plot::render_svg(deck_peak_figure({d}, "h"))});
  page.sections = {s};
  const std::string h = study::render_html(page);
  std::set<std::string> ids;
  std::size_t count = 0;
  for (std::size_t p = h.find(" id="); p != std::string::npos; p = h.find(" id=", p + 1)) {
    const char q = h[p + 4];
    const auto e = h.find(q, p + 5);
    ids.insert(h.substr(p + 5, e - p - 5));
    ++count;
  }
  BOOST_TEST_MESSAGE(count << " ids in the page");
  BOOST_TEST(count > 10u);
  BOOST_TEST(ids.size() == count);  // no id twice
  // Every internal reference points at an id of its own figure.
  for (std::size_t p = h.find("href='#"); p != std::string::npos; p = h.find("href='#", p + 1)) {
    const auto e = h.find('\'', p + 7);
    BOOST_TEST(ids.count(h.substr(p + 7, e - p - 7)), h.substr(p, e - p));
  }
}

BOOST_AUTO_TEST_SUITE_END()
