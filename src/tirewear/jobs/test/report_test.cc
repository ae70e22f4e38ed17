// The HTML report (jobs/report.h): min-max decimation keeps the extremes within the point
// bound, text is escaped, the tables' numbers are summary.json's own tokens, bad result files
// are input errors naming the file, a sweep's report lists every case, and the same folder
// gives the same bytes. The plotting libraries are stand-ins written by the test (the page's
// drawing is checked in a browser by tests/python/test_report_browser.py).
#include "tirewear/jobs/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.h"
#include "tirewear/common/errors.h"

#ifndef TIREWEAR_SOURCE_DIR
#define TIREWEAR_SOURCE_DIR "."
#endif

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using tirewear::cli_test::Outcome;
using tirewear::cli_test::ReadFile;
using tirewear::cli_test::Tirewear;
using tirewear::jobs::DecimateMinMax;
using tirewear::jobs::HtmlEscape;
using tirewear::jobs::ReportHtml;
using tirewear::jobs::ReportOptions;

// ---- decimation ----

/// A long signal with one spike up and one down inside a bucket (never at its ends).
std::vector<double> Signal(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(0.001 * static_cast<double>(i));
  v[n / 3 + 7] = 5.0;
  v[2 * n / 3 + 11] = -4.0;
  return v;
}

TEST(ReportDecimation, KeepsTheExtremesWithinTheBound) {
  for (std::size_t n : {2001u, 40'000u, 123'457u, 1'000'000u}) {
    const std::vector<double> v = Signal(n);
    const std::vector<std::size_t> kept = DecimateMinMax(v, 2000);
    EXPECT_LE(kept.size(), 2000u) << n;
    EXPECT_GE(kept.size(), 1000u) << n;  // about 4 per bucket (500 buckets)
    EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
    EXPECT_EQ(std::adjacent_find(kept.begin(), kept.end()), kept.end()) << "an index twice";
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), n - 1);
    // The oracle: the input's own minimum and maximum are among the kept samples.
    double lo = v[kept[0]], hi = v[kept[0]];
    for (std::size_t k : kept) {
      lo = std::min(lo, v[k]);
      hi = std::max(hi, v[k]);
    }
    EXPECT_EQ(lo, *std::min_element(v.begin(), v.end())) << n;
    EXPECT_EQ(hi, *std::max_element(v.begin(), v.end())) << n;
  }
}

TEST(ReportDecimation, KeepsEveryLocalExtremeOfEachTimeWindow) {
  // Each of the 500 equal windows of the input keeps its own minimum and maximum (the oracle:
  // a scan of that window of the input), so a plot's envelope is the data's.
  const std::size_t n = 100'000;
  const std::vector<double> v = Signal(n);
  const std::vector<std::size_t> kept = DecimateMinMax(v, 2000);
  for (std::size_t b = 0; b < 500; ++b) {
    const std::size_t lo = b * n / 500, hi = (b + 1) * n / 500;
    const double wmin = *std::min_element(v.begin() + lo, v.begin() + hi);
    const double wmax = *std::max_element(v.begin() + lo, v.begin() + hi);
    bool has_min = false, has_max = false;
    for (std::size_t k : kept) {
      if (k >= lo && k < hi) {
        has_min = has_min || v[k] == wmin;
        has_max = has_max || v[k] == wmax;
      }
    }
    EXPECT_TRUE(has_min && has_max) << "window " << b;
  }
}

TEST(ReportDecimation, ShortSeriesKeptWhole) {
  const std::vector<double> v = {3.0, 1.0, 2.0};
  EXPECT_EQ(DecimateMinMax(v, 2000), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(DecimateMinMax({}, 2000).empty());
}

TEST(ReportHtmlEscape, EscapesMarkupAndQuotes) {
  EXPECT_EQ(HtmlEscape(R"(<a href="x">Tom & 'Jerry'</a>)"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; &#39;Jerry&#39;&lt;/a&gt;");
  EXPECT_EQ(HtmlEscape("plain"), "plain");
}

// ---- reports of result folders ----

class Report : public tirewear::cli_test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    // Stand-ins for the three plotting libraries (one of them holding "</script>", which the
    // page must not end early on).
    const fs::path web = dir_ / "web";
    for (const char* f : {"vega/build/vega.min.js", "vega-lite/build/vega-lite.min.js",
                          "vega-embed/build/vega-embed.min.js"}) {
      fs::create_directories((web / f).parent_path());
      std::ofstream(web / f) << "var stand_in = \"</script>\";\n";
    }
    options_.web_dir = web.string();
    ::setenv("TIREWEAR_WEB_DIR", web.c_str(), 1);  // for `tirewear report` started here
  }
  void TearDown() override {
    ::unsetenv("TIREWEAR_WEB_DIR");
    TempDirTest::TearDown();
  }
  /// `tirewear run` of the embedded default scenario (the R25B drum test) into dir_/run.
  fs::path RunDefault() {
    const fs::path out = dir_ / "run";
    const Outcome o = Tirewear("run --output " + out.string(), dir_.string());
    EXPECT_EQ(o.status, 0) << o.output;
    return out;
  }
  ReportOptions options_;
};

/// The text between `open` and the next `close` from pos (moved past it); "" at the end.
std::string Between(const std::string& s, const std::string& open, const std::string& close,
                    std::size_t* pos) {
  const std::size_t a = s.find(open, *pos);
  if (a == std::string::npos) {
    *pos = std::string::npos;
    return "";
  }
  const std::size_t b = s.find(close, a + open.size());
  *pos = b == std::string::npos ? b : b + close.size();
  return s.substr(a + open.size(),
                  b == std::string::npos ? std::string::npos : b - a - open.size());
}

/// The (data-key, data-value) cells of each summary table, by its data-tire.
std::map<std::string, std::vector<std::pair<std::string, std::string>>> TableCells(
    const std::string& html) {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> out;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    const std::string table =
        Between(html, "<table class=\"tw-summary\" data-tire=\"", "</table>", &pos);
    if (pos == std::string::npos) break;
    auto& cells = out[table.substr(0, table.find('"'))];
    std::size_t c = 0;
    while (c != std::string::npos) {
      const std::string key = Between(table, "<td data-key=\"", "\"", &c);
      if (c == std::string::npos) break;
      const std::string value = Between(table, "data-value=\"", "\"", &c);
      cells.emplace_back(key, value);
    }
  }
  return out;
}

TEST_F(Report, TableValuesAreSummaryJsonTokens) {
  const fs::path run = RunDefault();
  const std::string html = ReportHtml(run.string(), options_);
  const nlohmann::ordered_json summary =
      nlohmann::ordered_json::parse(ReadFile(run / "summary.json"));
  const auto tables = TableCells(html);
  ASSERT_EQ(tables.size(), summary["tires"].size());  // one tire: no all_tires table
  for (const auto& tire : summary["tires"]) {
    const auto it = tables.find(tire["name"].get<std::string>());
    ASSERT_NE(it, tables.end());
    // Every number of every phase and of the total, as summary.json prints it.
    std::size_t expected_cells = 0;
    std::vector<std::pair<std::string, const nlohmann::ordered_json*>> rows;
    for (const auto& p : tire["phases"]) rows.emplace_back(p["name"].get<std::string>(), &p);
    rows.emplace_back("total", &tire["total"]);
    for (const auto& [name, p] : rows) {
      for (auto f = p->begin(); f != p->end(); ++f) {
        if (f.value().is_number()) ++expected_cells;
      }
    }
    EXPECT_EQ(it->second.size(), expected_cells);
    for (const auto& [key, value] : it->second) {
      const std::string phase = key.substr(0, key.find('.'));
      const std::string field = key.substr(key.find('.') + 1);
      const nlohmann::ordered_json* p = nullptr;
      for (const auto& [name, row] : rows) {
        if (name == phase) p = row;
      }
      ASSERT_NE(p, nullptr) << key;
      EXPECT_EQ(value, (*p)[field].dump()) << key;
      // The token is summary.json's own text.
      EXPECT_THAT(ReadFile(run / "summary.json"), HasSubstr("\"" + field + "\": " + value));
    }
  }
}

TEST_F(Report, ShowsTheWarningsAndTheScenario) {
  const fs::path run = RunDefault();
  const std::string html = ReportHtml(run.string(), options_);
  const auto summary = nlohmann::json::parse(ReadFile(run / "summary.json"));
  std::size_t items = 0;
  for (std::size_t p = 0; (p = html.find("<li class=\"tw-warning\"", p)) != std::string::npos;
       ++p) {
    ++items;
  }
  EXPECT_EQ(items, summary["warnings"].size());
  for (const auto& w : summary["warnings"]) {
    EXPECT_THAT(html, HasSubstr("data-code=\"" + w["code"].get<std::string>() + "\""));
  }
  if (summary["warnings"].empty()) {
    EXPECT_THAT(html, HasSubstr("no warnings"));
  }
  // run writes scenario.toml; the report shows it escaped.
  ASSERT_TRUE(fs::exists(run / "scenario.toml"));
  EXPECT_THAT(html, HasSubstr("<details id=\"scenario\"><summary>Scenario</summary>"));
  EXPECT_THAT(html, HasSubstr(HtmlEscape(ReadFile(run / "scenario.toml"))));
  // The stand-in library's "</script>" is written so that it does not close its element.
  EXPECT_THAT(html, HasSubstr("var stand_in = \"<\\/script>\";"));
  for (const char* plot :
       {"profile-tire", "depthmap-tire", "ts-speed", "ts-temperatures", "ts-cumulative-mass"}) {
    EXPECT_THAT(html, HasSubstr(std::string("class=\"tw-plot\" id=\"plot-") + plot + "\""));
  }
}

TEST_F(Report, SameFolderSameBytes) {
  const fs::path run = RunDefault();
  EXPECT_EQ(ReportHtml(run.string(), options_), ReportHtml(run.string(), options_));
  const Outcome a = Tirewear("report " + run.string() + " --output " + (dir_ / "a.html").string());
  EXPECT_EQ(a.status, 0) << a.output;
}

TEST_F(Report, MissingOrBrokenSummaryIsAnInputError) {
  const fs::path run = RunDefault();
  const std::string text = ReadFile(run / "summary.json");
  fs::remove(run / "summary.json");
  try {
    ReportHtml(run.string(), options_);
    ADD_FAILURE() << "no error";
  } catch (const tirewear::common::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr((run / "summary.json").string()));
  }
  // Cut inside line 3: the message names the file and a line.
  const std::size_t cut = text.find('\n', text.find('\n', text.find('\n') + 1) + 1) - 3;
  std::ofstream(run / "summary.json") << text.substr(0, cut);
  try {
    ReportHtml(run.string(), options_);
    ADD_FAILURE() << "no error";
  } catch (const tirewear::common::InputError& e) {
    EXPECT_EQ(e.file(), (run / "summary.json").string());
    EXPECT_GT(e.line(), 0);
  }
  // A summary without its tires names the key.
  std::ofstream(run / "summary.json") << R"({"scenario": "x", "warnings": []})";
  try {
    ReportHtml(run.string(), options_);
    ADD_FAILURE() << "no error";
  } catch (const tirewear::common::InputError& e) {
    EXPECT_EQ(e.key(), "tires");
  }
  // The command line: exit 2, the file named.
  fs::remove(run / "summary.json");
  const Outcome o = Tirewear("report " + run.string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("summary.json"));
}

TEST_F(Report, MissingLibraryNamesItAndTheInstallScript) {
  const fs::path run = RunDefault();
  ReportOptions o = options_;
  o.web_dir = (dir_ / "nowhere").string();
  try {
    ReportHtml(run.string(), o);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir_ / "nowhere" / "vega/build/vega.min.js").string()));
    EXPECT_THAT(e.what(), HasSubstr("scripts/install_deps.sh"));
  }
}

TEST_F(Report, SweepReportListsEveryCase) {
  const fs::path out = dir_ / "sweep";
  const Outcome o = Tirewear("sweep " + std::string(TIREWEAR_SOURCE_DIR) +
                                 "/scenarios/r25b_load_sweep.toml -j 2 --output " + out.string(),
                             dir_.string(), 600);
  ASSERT_EQ(o.status, 0) << o.output;
  const std::string html = ReportHtml(out.string(), options_);
  const std::string csv = ReadFile(out / "sweep.csv");
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;  // less the header
  ASSERT_GT(rows, 1);
  for (int i = 0; i < rows; ++i) {
    EXPECT_THAT(html, HasSubstr("<tr data-case=\"" + std::to_string(i) + "\">"));
  }
  EXPECT_THAT(html, HasSubstr("id=\"plot-sweep-total_mass_loss_g\""));
  EXPECT_THAT(html, HasSubstr(HtmlEscape(ReadFile(out / "case_000" / "scenario.toml"))));
  EXPECT_EQ(html, ReportHtml(out.string(), options_));
}

}  // namespace
