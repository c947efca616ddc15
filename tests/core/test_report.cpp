// The crash report's pieces that can be checked by hand: reading a tiny hand-written state,
// the choice of frames every 10 ms, the sums of a stacked-area plot, and that a title cannot
// break the page's HTML.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "macrocrash/output/report.hpp"
#include "macrocrash/output/svg_plot.hpp"

namespace {

using namespace macrocrash::output;

// Three points, one line cell and one polyline cell of three points (two segments).
constexpr const char* kVtu = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
<UnstructuredGrid>
<Piece NumberOfPoints="3" NumberOfCells="2">
<PointData Vectors="displacement_mm">
<DataArray type="Float64" Name="displacement_mm" NumberOfComponents="3" format="ascii">
9 9 9
9 9 9
9 9 9
</DataArray>
</PointData>
<Points>
<DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 0 0
100 0 -2.5
1e2 50 0
</DataArray>
</Points>
<Cells>
<DataArray type="Int32" Name="connectivity" format="ascii">
0 1
0 1 2
</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">
2 5 </DataArray>
<DataArray type="UInt8" Name="types" format="ascii">
3 4 </DataArray>
</Cells>
</Piece>
</UnstructuredGrid>
</VTKFile>
)";

TEST(Report, ReadsTheCurrentPointsAndTheCellsAsSegments) {
  const VtuState s = parse_vtu(kVtu);
  ASSERT_EQ(s.points.size(), 3u);  // from <Points>, not the displacement array before it
  EXPECT_EQ(s.points[1], (std::array<double, 3>{100, 0, -2.5}));
  EXPECT_EQ(s.points[2], (std::array<double, 3>{100, 50, 0}));
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.segments[0], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(s.segments[1], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(s.segments[2], (std::array<int, 2>{1, 2}));
}

TEST(Report, RefusesABrokenState) {
  std::string wrong_count = kVtu;
  wrong_count.replace(wrong_count.find("NumberOfPoints=\"3\""), 18, "NumberOfPoints=\"4\"");
  EXPECT_THROW(parse_vtu(wrong_count), std::runtime_error);
  std::string bad_index = kVtu;
  bad_index.replace(bad_index.find("0 1 2"), 5, "0 1 7");
  EXPECT_THROW(parse_vtu(bad_index), std::runtime_error);
  EXPECT_THROW(parse_vtu("<VTKFile/>"), std::runtime_error);
  std::string letters = kVtu;
  letters.replace(letters.find("100 0 -2.5"), 10, "100 zero 0");
  EXPECT_THROW(parse_vtu(letters), std::runtime_error);
}

TEST(Report, ReadsTheStateListOfThePvd) {
  const auto states = parse_pvd(
      "<VTKFile type=\"Collection\">\n<Collection>\n<DataSet timestep=\"0\" group=\"\" "
      "part=\"0\" file=\"states/state_0000.vtu\"/>\n"
      "<DataSet timestep=\"5.25\" group=\"\" part=\"0\" file=\"states/state_0001.vtu\"/>\n"
      "</Collection>\n</VTKFile>\n");
  ASSERT_EQ(states.size(), 2u);
  EXPECT_EQ(states[1].time_ms, 5.25);
  EXPECT_EQ(states[1].file, "states/state_0001.vtu");
  // A collection of no states is one; text that is no collection is not "no states".
  EXPECT_TRUE(
      parse_pvd("<VTKFile type=\"Collection\"><Collection>\n</Collection></VTKFile>").empty());
  EXPECT_THROW(parse_pvd("garbage\n"), std::runtime_error);
  EXPECT_THROW(parse_pvd(""), std::runtime_error);
  EXPECT_THROW(parse_pvd("<VTKFile type=\"Collection\">\n<Collection>\n<DataSet timestep=\"0\" "
                         "file=\"states/state_0000.vtu\"/>\n"),  // cut short
               std::runtime_error);
}

TEST(Report, FramesAreTheStatesNearestToEveryTenMilliseconds) {
  // States every 5 ms and a last one at 67 ms (a run stopped at the rebound): 0, 10, ..., 60,
  // and for 70 the state at 67 (nearer than 65; 70 is less than half an interval past it).
  std::vector<double> t;
  for (int k = 0; k <= 13; ++k) t.push_back(5.0 * k);
  t.push_back(67);
  const auto f = frames_every(t, 10);
  EXPECT_EQ(f, (std::vector<std::size_t>{0, 2, 4, 6, 8, 10, 12, 14}));
  // States every 3 ms to 21 ms: nearest to 0, 10 (9), 20 (21).
  EXPECT_EQ(frames_every({0, 3, 6, 9, 12, 15, 18, 21}, 10), (std::vector<std::size_t>{0, 3, 7}));
  // Sparse states: a state nearest to two targets is drawn once.
  EXPECT_EQ(frames_every({0, 40}, 10), (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(frames_every({}, 10).empty());
}

TEST(Report, FramesEndWithTheLastStateAndShortRunsGetAShorterInterval) {
  // A run interrupted at 4 ms with states every ms: at 10 ms only t = 0 would show; the last
  // state is always drawn, and the interval for 4 ms is 1 ms (three intervals at least).
  const std::vector<double> early{0, 1, 2, 3, 4};
  EXPECT_EQ(frames_every(early, 10), (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(frame_interval(4), 1);
  EXPECT_EQ(frames_every(early, frame_interval(4)), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  // 63 ms with states every 5 ms: 0, 10, ..., 60 and the last state at 63 (70 is more than
  // half an interval past it).
  std::vector<double> t;
  for (int k = 0; k <= 12; ++k) t.push_back(5.0 * k);
  t.push_back(63);
  EXPECT_EQ(frames_every(t, 10), (std::vector<std::size_t>{0, 2, 4, 6, 8, 10, 12, 13}));
  EXPECT_EQ(frame_interval(67), 10);
  EXPECT_EQ(frame_interval(30), 10);
  EXPECT_EQ(frame_interval(25), 5);
  EXPECT_EQ(frame_interval(8), 2);
  EXPECT_DOUBLE_EQ(frame_interval(0.5), 0.1);
  EXPECT_EQ(frame_interval(0), 10);  // a single state at t = 0
}

TEST(Report, StackedAreasAreRunningSums) {
  const std::vector<PlotSeries> parts{
      {"a", "#000", {{0, 1}, {1, 2}, {2, 3}}, false, false},
      {"b", "#111", {{0, 10}, {1, 20}}, false, false},
      {"c", "#222", {{0, 100}, {1, std::nan("")}, {2, 5}}, false, false}};
  const auto s = stacked_series(parts);
  ASSERT_EQ(s.size(), 3u);
  for (const auto& p : s) EXPECT_EQ(p.points.size(), 2u);  // cut to the shortest
  EXPECT_EQ(s[0].points[1].second, 2);
  EXPECT_EQ(s[1].points[0].second, 11);
  EXPECT_EQ(s[1].points[1].second, 22);
  EXPECT_EQ(s[2].points[0].second, 111);
  EXPECT_EQ(s[2].points[1].second, 22);  // no data adds nothing
  EXPECT_EQ(s[2].points[1].first, 1);
  Plot plot{"energy", "t", "E", parts, true};
  const std::string svg = line_plot_svg(plot);
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 0, true);
  std::size_t polygons = 0;
  for (std::size_t at = svg.find("<polygon"); at != std::string::npos;
       at = svg.find("<polygon", at + 1))
    ++polygons;
  EXPECT_EQ(polygons, 3u);
}

TEST(Report, TitlesAreEscapedAndTheFolderIsChecked) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("macrocrash-test-report." + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  EXPECT_THROW(report_html(dir.string(), {}), ReportInputError);  // no summary.json
  std::ofstream(dir / "summary.json")
      << R"({"title": "</title><script>alert(1)</script> & \"crash\"", "status": "completed",
            "crash": {"body": "cell", "olc_g": 21.5, "peak_deceleration_cfc60_g": null}})";
  EXPECT_THROW(report_html(dir.string(), {}), ReportInputError);  // no history.csv
  std::ofstream(dir / "history.csv") << "time_ms,kinetic_J,internal_J\n0,10,0\n1,4,6\n";
  const std::string html = report_html(dir.string(), {});
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_NE(
      html.find("&lt;/title&gt;&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;crash&quot;"),
      std::string::npos);
  EXPECT_NE(html.find("Occupant load criterion, OLC (g)</th><td>21.5"), std::string::npos);
  EXPECT_NE(html.find("data-plot=\"energy\""), std::string::npos);
  EXPECT_EQ(html.find("data-plot=\"part_energy\""), std::string::npos);
  EXPECT_NE(html.find("libjs-three"), std::string::npos);  // no three.js given: says so
  std::filesystem::remove_all(dir);
}

// A results folder with the given summary and history (and no states), removed at the end.
class ReportFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("macrocrash-test-report-folder." + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  // The ReportInputError's message, or "" when the report is written.
  std::string error() {
    try {
      report_html(dir_.string(), {});
    } catch (const ReportInputError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(ReportFolder, DamagedFilesAreNamedWithTheirLine) {
  write("summary.json", R"({"status": "completed"})");
  const std::string history = (dir_ / "history.csv").string();
  write("history.csv", "time_ms,kinetic_J\n0,10\n0.5\n");
  EXPECT_EQ(error(),
            history +
                ":3: 1 values for the header's 2 columns (a row cut short or run together: "
                "a damaged file)");
  write("history.csv", "time_ms,kinetic_J\n0,10\n0.5,abc\n");
  EXPECT_EQ(error(), history + ":3: kinetic_J: 'abc' is not a number");
  write("history.csv", "time_ms,kinetic_J\n0,inf\n");
  EXPECT_TRUE(error().starts_with(history + ":2: kinetic_J: 'inf' is not"));
  write("history.csv", "kinetic_J\n10\n");
  EXPECT_EQ(error(), history + ":1: time_ms: no such column");
  write("history.csv", "time_ms,kinetic_J\n0,10\n");
  EXPECT_EQ(error(), "");  // no states.pvd: a report without states
  write("states.pvd", "garbage\n");
  EXPECT_TRUE(error().starts_with((dir_ / "states.pvd").string() + ": not a ParaView collection"));
  std::filesystem::remove(dir_ / "states.pvd");
  std::filesystem::remove(dir_ / "summary.json");
  std::filesystem::create_directory(dir_ / "summary.json");
  EXPECT_EQ(error(), (dir_ / "summary.json").string() + ": a directory, not a file");
  const std::string file = (dir_ / "history.csv").string();
  try {
    report_html(file, {});
    ADD_FAILURE() << "a file was taken for a results folder";
  } catch (const ReportInputError& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": not a folder (give the results folder of macrocrash run)");
  }
}

TEST_F(ReportFolder, TablesAndLegendsUseTheRunsNames) {
  // A wall never touched (null, or -1 from older runs), output elements 4, 10 and 12, and a
  // wall and a part whose names are not column names.
  write("summary.json", R"({"status": "completed",
      "walls": {"w<&>": {"peak_force_kN": 0, "contact_start_ms": null, "contact_end_ms": null},
                "old": {"peak_force_kN": 0, "contact_start_ms": -1, "contact_end_ms": -1}},
      "parts": {"B-pillar 2": {"energy_J": 5}},
      "elements": {"10": {"crush_mm": 1}, "12": {"crush_mm": 2}, "4": {"crush_mm": 3}}})");
  write("history.csv",
        "time_ms,kinetic_J,wall_w____force_kN,wall_old_force_kN,part_B_pillar_2_energy_J\n"
        "0,10,0,0,0\n1,5,3,0,5\n");
  const std::string html = report_html(dir_.string(), {});
  EXPECT_NE(html.find("<tr><td>w&lt;&amp;&gt;</td><td>0</td><td>—</td><td>—</td><td>—</td><td>—"
                      "</td><td>—</td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr><td>old</td><td>0</td><td>—</td><td>—</td><td>—</td><td>—</td><td>—"
                      "</td></tr>"),
            std::string::npos);
  EXPECT_EQ(html.find("-1</td>"), std::string::npos);
  const auto at4 = html.find("<tr><td>4</td>"), at10 = html.find("<tr><td>10</td>"),
             at12 = html.find("<tr><td>12</td>");
  ASSERT_NE(at4, std::string::npos);
  EXPECT_LT(at4, at10);
  EXPECT_LT(at10, at12);
  EXPECT_NE(html.find(">wall w&lt;&amp;&gt;<"), std::string::npos);  // the force plot's legend
  EXPECT_NE(html.find(">B-pillar 2<"), std::string::npos);           // the part energy's
  EXPECT_EQ(html.find("w____"), std::string::npos);
  EXPECT_EQ(html.find("B_pillar_2<"), std::string::npos);
}

// A results folder of one state (kVtu) and a short history, with the given summary: the
// report of it, and the folder removed.
std::string report_of_one_state(const std::string& name, const std::string& summary) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("macrocrash-test-report-" + name + "." + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "states");
  std::ofstream(dir / "summary.json") << summary;
  std::ofstream(dir / "history.csv") << "time_ms,kinetic_J,internal_J\n0,10,0\n1,4,6\n";
  std::ofstream(dir / "states" / "state_0000.vtu") << kVtu;
  std::ofstream(dir / "states.pvd")
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n"
         "<DataSet timestep=\"0\" file=\"states/state_0000.vtu\"/>\n</Collection>\n</VTKFile>\n";
  const std::string html = report_html(dir.string(), {});
  std::filesystem::remove_all(dir);
  return html;
}

TEST(Report, DrawsTheWallsAndBarriersInTheFrames) {
  // A wall at x = 0 facing +x and a barrier's block behind a face at x = -90 (450 mm deep, a
  // 90 mm bumper in front): in both frames the wall's trace is a line of constant x (its normal
  // is along x, the views' first axis), and the block with its bumper is three layers of four
  // corners joined by 4 + 4 + 4 edges on the layers and 4 + 4 between them, 20 in all.
  const std::string html = report_of_one_state("walls", R"({"title": "walls", "status": "completed",
      "walls": {"wall": {"point_mm": [0, 0, 0], "normal": [1, 0, 0],
                         "velocity_m_per_s": [0, 0, 0]}},
      "barriers": {"odb": {"point_mm": [-90, 0, 0], "normal": [1, 0, 0], "up": [0, 0, 1],
                           "width_mm": 1000, "height_mm": 600, "depth_mm": 450,
                           "bumper_depth_mm": 90}}})");
  auto paths = [&](const std::string& cls) {
    std::vector<std::string> out;
    for (std::size_t at = html.find("class=\"" + cls + "\" d=\""); at != std::string::npos;
         at = html.find("class=\"" + cls + "\" d=\"", at + 1)) {
      const std::size_t from = html.find("d=\"", at) + 3;
      out.push_back(html.substr(from, html.find('"', from) - from));
    }
    return out;
  };
  const auto walls = paths("wall"), barriers = paths("barrier");
  ASSERT_EQ(walls.size(), 2u);  // top and side view
  ASSERT_EQ(barriers.size(), 2u);
  for (const std::string& d : walls) {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    ASSERT_EQ(std::sscanf(d.c_str(), "M%lf %lfL%lf %lf", &x0, &y0, &x1, &y1), 4) << d;
    EXPECT_NEAR(x0, x1, 0.11) << d;  // coordinates are written to 0.1 px
    EXPECT_GT(std::abs(y1 - y0), 1000.0) << d;
  }
  for (const std::string& d : barriers) EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 20) << d;
}

TEST(Report, DrawsAWallOfFiniteSizeAsItsRectangle) {
  // A 1000 x 650 mm wall at x = -540 facing +x, up along z: its four edges in each view; seen
  // from the top (x, y) the rectangle is a line of constant x 1000 mm long, from the side (x, z)
  // one 650 mm long: at one scale for both views, their lengths are in the ratio 1000 : 650.
  const std::string html =
      report_of_one_state("finite", R"({"title": "finite wall", "status": "completed",
      "walls": {"block": {"point_mm": [-540, 0, 0], "normal": [1, 0, 0], "up": [0, 0, 1],
                          "size_mm": [1000, 650], "velocity_m_per_s": [0, 0, 0]}}})");
  std::vector<double> spans;
  for (std::size_t at = html.find("class=\"wall\" d=\""); at != std::string::npos;
       at = html.find("class=\"wall\" d=\"", at + 1)) {
    const std::size_t from = html.find("d=\"", at) + 3;
    const std::string d = html.substr(from, html.find('"', from) - from);
    EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 4) << d;
    double lo = 1e300, hi = -1e300, xlo = 1e300, xhi = -1e300;
    for (std::size_t k = 0; (k = d.find_first_of("ML", k)) != std::string::npos; ++k) {
      double x = 0, y = 0;
      ASSERT_EQ(std::sscanf(d.c_str() + k + 1, "%lf %lf", &x, &y), 2) << d;
      lo = std::min(lo, y), hi = std::max(hi, y), xlo = std::min(xlo, x), xhi = std::max(xhi, x);
    }
    EXPECT_NEAR(xlo, xhi, 0.11) << d;
    spans.push_back(hi - lo);
  }
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_NEAR(spans[0] / spans[1], 1000.0 / 650.0, 0.01);
}

}  // namespace
