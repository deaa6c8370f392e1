// Issue 12's defects in the written results, each with the test that would have caught it:
// whatif --out writes its results, sweep.csv names its varied key and a failure's cause, the
// report has no duplicate element ids, and case files are written with the shortest exact digits.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/cases/case_writer.hpp"
#include "syncopt/common/text.hpp"
#include "syncopt/report/optimise_files.hpp"
#include "syncopt/report/provenance.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

TEST(Outputs, WhatifOutWritesItsResults) {
  const auto dir = test::scratch_dir("whatif_out");
  const std::string out = (dir / "w").string();
  const test::CliResult r = test::run_cli("whatif --case '" + test::bundled_case("dct6.toml").string() +
                                              "' --gear 4 --oil-temp 0 --out '" + out + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::read_text(std::filesystem::path(out) / "whatif.txt"), r.out);
  const nlohmann::json j = nlohmann::json::parse(test::read_text(std::filesystem::path(out) / "whatif.json"));
  ASSERT_EQ(j["gears"].size(), 1u);
  EXPECT_EQ(j["gears"][0]["gear"], 4);
}

// Issue 40 section 6: a one-gear report lists that gear's inputs alone, has its summary on the
// verdict's page, and shows a design variable sitting on its bound in the file's unit, said so.
TEST(Outputs, AOneGearReportShowsItsGearsInputsAndABoundInTheFilesUnit) {
  const auto dir = test::scratch_dir("one_gear_report");
  const std::string out = (dir / "r").string();
  const test::CliResult r = test::run_cli("--case '" + test::bundled_case("dct6.toml").string() +
                                              "' check --gear 4 --set gears.4.cone.angle_deg=6 --out '" + out + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = test::read_text(std::filesystem::path(out) / "report.md");
  EXPECT_NE(md.find("Gears 1, 2, 3, 5, 6 were not checked: their inputs are left out"), std::string::npos);
  EXPECT_EQ(md.find("where it differs"), std::string::npos);
  EXPECT_LT(md.find("## Summary"), md.find("## Contents")) << "the summary on the verdict's page";
  EXPECT_NE(md.find("| geometry | 0.0 % (tight) | 6 | 6 | deg |  | cone angle at its lower bound (R_I / R_C"), std::string::npos)
      << md.substr(md.find("| geometry |"), 200);
}

// The key shape the README's table writes, `{a, b: [{c, d?}]}` (`?`: not always present), as
// nested key sets; parsed from the table's row for a file.
struct Shape {
  std::map<std::string, Shape> keys; // a key and the shape of its object (or its list's objects)
  std::set<std::string> optional;
};

Shape parse_shape(const std::string& text, std::size_t& at) {
  Shape s;
  auto skip = [&] {
    while (at < text.size() && (text[at] == ' ' || text[at] == '[' || text[at] == ']')) ++at;
  };
  skip();
  EXPECT_EQ(text[at], '{') << text.substr(at);
  ++at;
  while (at < text.size()) {
    skip();
    if (text[at] == '}') return ++at, s;
    std::string key;
    while (at < text.size() && (std::isalnum(static_cast<unsigned char>(text[at])) || text[at] == '_')) key += text[at++];
    if (text[at] == '?') s.optional.insert(key), ++at;
    Shape inner;
    if (text[at] == ':') {
      ++at;
      inner = parse_shape(text, at);
      skip();
    }
    s.keys[key] = inner;
    if (text[at] == ',') ++at;
  }
  return s;
}

// Every key the README names is in the JSON (unless optional), and every key of the JSON is in
// the README (provenance is said once for every file).
void expect_shape(const Shape& readme, const nlohmann::json& j, const std::string& where) {
  const nlohmann::json& object = j.is_array() ? (j.empty() ? nlohmann::json::object() : j.back()) : j;
  if (!object.is_object() || object.empty()) return;
  for (const auto& [key, inner] : readme.keys) {
    if (!object.contains(key)) {
      EXPECT_TRUE(readme.optional.count(key)) << where << "." << key << ": in the README, not in the file";
      continue;
    }
    if (!inner.keys.empty()) expect_shape(inner, object.at(key), where + "." + key);
  }
  for (const auto& [key, value] : object.items()) {
    if (key == "provenance") continue;
    EXPECT_TRUE(readme.keys.count(key)) << where << "." << key << ": in the file, not in the README";
  }
}

// Issue 36 item 15: the README's whatif.json fields differed from the file's.
TEST(Outputs, TheReadmeSaysTheFieldsOfWhatifJson) {
  const std::string readme = test::read_text(std::filesystem::path(SYNCOPT_SOURCE_DIR) / "README.md");
  const std::size_t row = readme.find("| `whatif.txt`, `whatif.json` (`whatif`) |");
  ASSERT_NE(row, std::string::npos);
  std::size_t at = readme.find("`{", row) + 1;
  const Shape shape = parse_shape(readme, at);
  const auto dir = test::scratch_dir("whatif_shape");
  const std::string out = (dir / "w").string();
  // A 5 deg cone fails at both temperatures and is fixable: every field is there.
  const test::CliResult r = test::run_cli("--set cone.angle_deg=5 whatif --oil-temp 40,20 --out '" + out + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(std::filesystem::path(out) / "whatif.json"));
  ASSERT_FALSE(j.at("gears").at(0).at("fixes").empty());
  expect_shape(shape, j, "whatif.json");
  std::filesystem::remove_all(dir);
}

TEST(Outputs, SweepCsvNamesItsKeyAndEachFailuresCause) {
  const auto dir = test::scratch_dir("sweep_csv");
  const std::string out = (dir / "s").string();
  const test::CliResult r = test::run_cli("sweep --param actuator.supply_pressure_bar --values 3,20 --out '" + out + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = test::read_text(std::filesystem::path(out) / "sweep.csv");
  EXPECT_EQ(csv.rfind("actuator.supply_pressure_bar,outcome,cause,total_time_s,", 0), 0u) << csv;
  // 3 bar x 177 mm^2 cannot break the detent away: the row says so, with its numbers.
  const std::string failed = csv.substr(csv.find("\n3,") + 1);
  EXPECT_EQ(failed.rfind("3,no_breakaway,P_IN A_S = ", 0), 0u) << failed;
  EXPECT_NE(csv.find("\n20,engaged,,"), std::string::npos) << csv;
}

TEST(Outputs, ReportHasNoDuplicateElementIds) {
  const auto dir = test::scratch_dir("report_ids");
  const std::string out = (dir / "r").string();
  const test::CliResult r = test::run_cli("check --case '" + test::bundled_case("dct6.toml").string() + "' --gear 4 --out '" + out + "'", dir);
  ASSERT_LE(r.exit_code, 1) << r.err;
  const std::string html = test::read_text(std::filesystem::path(out) / "report.html");
  std::map<std::string, int> ids;
  for (const char* open : {"id=\"", "id='"}) {
    const char close = open[3];
    for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 4))
      ++ids[html.substr(at + 4, html.find(close, at + 4) - at - 4)];
  }
  ASSERT_GT(ids.size(), 20u); // the figures are there
  for (const auto& [id, count] : ids) EXPECT_EQ(count, 1) << id;
  // Every local reference points at an id of the page.
  for (const auto& [open, close] : {std::pair{std::string("href='#"), '\''}, std::pair{std::string("href=\"#"), '"'},
                                     std::pair{std::string("url(#"), ')'}}) {
    const std::string& o = open;
    for (std::size_t at = html.find(o); at != std::string::npos; at = html.find(o, at + o.size())) {
      const std::string id = html.substr(at + o.size(), html.find(close, at + o.size()) - at - o.size());
      EXPECT_TRUE(ids.count(id)) << o << id;
    }
  }
}

TEST(Outputs, MapsNameTheirDragFiguresByTheirGears) {
  const auto dir = test::scratch_dir("maps_names");
  const std::filesystem::path out = dir / "m";
  const test::CliResult r = test::run_cli("maps --out '" + out.string() + "'", dir); // the single-gear default case
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "pi_d_gear4_down_40C.svg"));
  EXPECT_FALSE(std::filesystem::exists(out / "pi_d_down_40C.svg")); // dragmap's name, for every gear at its speeds
}

TEST(Outputs, DragMapBreakdownOpposesSynchronisationOnEveryShift) {
  const auto dir = test::scratch_dir("dragmap_csv");
  const std::filesystem::path out = dir / "d";
  const test::CliResult r = test::run_cli("dragmap --case '" + test::bundled_case("dct6.toml").string() +
                                              "' --gear 4 --speeds 5 --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(test::read_text(out / "dragmap.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_NE(line.find(",clutch_nm,couette_nm,support_bearings_nm,intershaft_needles_nm,idler_needles_nm,churning_nm,windage_nm,"),
            std::string::npos) << line;
  std::set<std::string> shifts;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(cell);
    ASSERT_EQ(f.size(), 19u) << line;
    shifts.insert(f[1]);
    double sum = 0;
    for (int i = 11; i <= 17; ++i) sum += std::stod(f[i]);
    EXPECT_NEAR(sum, std::stod(f[4]), 1e-6 * std::abs(std::stod(f[4])) + 1e-9) << line; // components sum to t_d_nm
  }
  EXPECT_EQ(shifts, (std::set<std::string>{"down", "up"}));
}

TEST(Outputs, EvaluationRecordsNameTheirMargins) {
  const auto dir = test::scratch_dir("evaluations_csv");
  const std::filesystem::path out = dir / "o";
  const test::CliResult r = test::run_cli("optimise --solver nlopt --max-evaluations 20 --out '" + out.string() + "'", dir);
  ASSERT_LE(r.exit_code, 1) << r.err;
  std::istringstream csv(test::read_text(out / "evaluations_gear4_nlopt.csv"));
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("index,start,cone_angle_deg,mean_cone_diameter_mm,chamfer_angle_deg,chamfer_pitch_diameter_mm,objective_s,"
                         "cone_lock_margin,blocking_margin,",
                         0),
            0u)
      << header;
  EXPECT_NE(header.find(",sleeve_travel_margin,package_outer_radius_margin,package_inner_radius_margin,package_axial_margin,cone_pressure_margin,thermal_margin,"
                         "engages_1_margin,ok,feasible"), std::string::npos) << header;
}

// Line segments drawn by each gnuplot series of an SVG, in plot order (the key's sample included).
std::vector<int> segments_per_series(const std::string& svg) {
  std::vector<int> out;
  const std::string open = "<g id=\"gnuplot_plot_";
  for (std::size_t at = svg.find(open); at != std::string::npos;) {
    const std::size_t next = svg.find(open, at + open.size());
    const std::string chunk = svg.substr(at, next == std::string::npos ? std::string::npos : next - at);
    int lines = 0;
    for (std::size_t d = chunk.find(" d='"); d != std::string::npos; d = chunk.find(" d='", d + 4))
      for (std::size_t i = d + 4; i < chunk.size() && chunk[i] != '\''; ++i) lines += chunk[i] == 'L';
    out.push_back(lines);
    at = next;
  }
  return out;
}

TEST(Outputs, DimensionlessMapsDrawEveryFrictionCurve) {
  const auto dir = test::scratch_dir("maps_curves");
  const std::filesystem::path out = dir / "m";
  const test::CliResult r = test::run_cli("maps --set cone.count=3 --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"pi_c_map.svg", "pi_i_map.svg"}) {
    const std::string svg = test::read_text(out / name);
    const std::vector<int> series = segments_per_series(svg);
    ASSERT_GE(series.size(), 13u) << name; // 11 friction curves, the limit, the design
    for (int i = 0; i < 11; ++i) EXPECT_GE(series[i], 41) << name << " curve " << i; // 40 segments and the key's sample
    EXPECT_GE(series[11], 2) << name << ": the limit line";
  }
  // The lock limit of a triple cone is Pi_C = 3 (1 - lock margin) (mu_C,S / sin(alpha) = 1 - margin per cone).
  const std::string pi_c = test::read_text(out / "pi_c_map.svg");
  EXPECT_NE(pi_c.find("n_c = 3"), std::string::npos);
  EXPECT_NE(pi_c.find("design, static mu_C,S"), std::string::npos);
  EXPECT_NE(test::read_text(out / "pi_i_map.svg").find("R_I / R_C = 1.26<"), std::string::npos); // the design's, no 15-digit ratio clipped
}

// gear number -> the stroke colour of its series in a drag-map figure.
std::map<std::string, std::string> gear_strokes(const std::string& svg) {
  std::map<std::string, std::string> out;
  const std::string open = "<g id=\"gnuplot_plot_";
  for (std::size_t at = svg.find(open); at != std::string::npos;) {
    const std::size_t next = svg.find(open, at + open.size());
    const std::string chunk = svg.substr(at, next == std::string::npos ? std::string::npos : next - at);
    const std::size_t text = chunk.find("<text>gear "), stroke = chunk.find("stroke='rgb(");
    if (text != std::string::npos && stroke != std::string::npos)
      out[chunk.substr(text + 6, chunk.find('<', text + 6) - text - 6)] = chunk.substr(stroke + 8, chunk.find('\'', stroke + 8) - stroke - 8);
    at = next;
  }
  return out;
}

TEST(Outputs, EachGearKeepsItsColourInEveryFigure) {
  const auto dir = test::scratch_dir("gear_colours");
  const std::filesystem::path out = dir / "d";
  const test::CliResult r = test::run_cli("dragmap --case '" + test::bundled_case("dct6.toml").string() + "' --speeds 5 --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto down = gear_strokes(test::read_text(out / "pi_d_down_40C.svg"));
  auto up = gear_strokes(test::read_text(out / "pi_d_up_40C.svg"));
  // Each gear's capacity line is drawn in the gear's colour; then only the curves are compared.
  for (auto* figure : {&down, &up}) {
    for (auto it = figure->begin(); it != figure->end();) {
      const std::size_t limit = it->first.find(" limit (");
      if (limit == std::string::npos) {
        ++it;
        continue;
      }
      const std::string gear = it->first.substr(0, limit);
      ASSERT_TRUE(figure->count(gear)) << it->first;
      EXPECT_EQ(it->second, figure->at(gear)) << it->first;
      it = figure->erase(it);
    }
  }
  ASSERT_EQ(down.size(), 5u); // gears 1-5 have a gear above them
  ASSERT_EQ(up.size(), 5u);   // gears 2-6 one below
  int shared = 0;
  for (const auto& [gear, colour] : down)
    if (up.count(gear)) {
      EXPECT_EQ(colour, up.at(gear)) << gear;
      ++shared;
    }
  EXPECT_EQ(shared, 4);
  std::set<std::string> colours;
  for (const auto& [gear, colour] : down) colours.insert(colour);
  EXPECT_EQ(colours.size(), down.size()); // no two gears alike
  EXPECT_EQ(colours.count("rgb(255, 255,   0)"), 0u);
}

TEST(Outputs, OptimisedCasesAreOnTheManufacturingGridAndPassCheck) {
  const auto dir = test::scratch_dir("rounded_optima");
  const std::filesystem::path out = dir / "o";
  const test::CliResult r = test::run_cli("optimise --solver nlopt --json --out '" + out.string() + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& m = j["gears"][0]["manufacturable"];
  ASSERT_TRUE(m["feasible"].get<bool>());
  // On the grid: 0.01 deg, 0.1 mm; and no faster than the exact optimum, within 1 % of it.
  for (const auto& [key, step] : {std::pair{"cone_angle_deg", 0.01}, std::pair{"mean_cone_diameter_mm", 0.1},
                                  std::pair{"chamfer_angle_deg", 0.01}, std::pair{"chamfer_pitch_diameter_mm", 0.1}}) {
    const double v = m["design"][key].get<double>();
    EXPECT_NEAR(v / step, std::round(v / step), 1e-6) << key << " " << v;
  }
  const double exact = j["gears"][0]["objective_s"].get<double>(), rounded = m["objective_s"].get<double>();
  EXPECT_GE(rounded, exact * (1 - 1e-6));
  EXPECT_LE(rounded, exact * 1.01);
  // The cone angle sits on the lock limit at the optimum: rounded up, to the side that releases.
  EXPECT_GT(m["design"]["cone_angle_deg"].get<double>(), j["gears"][0]["design"]["cone_angle_deg"].get<double>());
  const std::string toml = test::read_text(out / "optimised_gear4_nlopt.toml");
  EXPECT_NE(toml.find("# rounded to 0.01 deg and 0.1 mm and re-checked"), std::string::npos);
  EXPECT_EQ(report::manufacturing_grid_words(" and "), "0.01 deg and 0.1 mm") << "from the design-variable table";
  const std::string angle = "\nangle_deg = " + m["design"]["cone_angle_deg"].dump() + "\n";
  EXPECT_NE(toml.find(angle), std::string::npos) << angle << toml.substr(0, 1500);
  const test::CliResult check = test::run_cli("check --strict --case '" + (out / "optimised_gear4_nlopt.toml").string() + "'", dir);
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

TEST(CaseWriter, EveryFreeTextKeyLoadsBackAsItselfWhateverItHolds) {
  // Issue 36 item 12: a case name with a line break (a TOML multi-line string, or --set
  // 'case.name="a\nb"') was written raw into every written case, which then did not load.
  const std::string hostile = "a\nb \"quoted\" back\\slash\ttab\r\x01\x1f\x7f # not a comment \xc3\xa9";
  int free_text_keys = 0;
  for (const cases::KeySpec& k : cases::case_schema()) {
    if (!k.text) continue;
    ++free_text_keys;
    model::Case c = cases::load_case_file(test::bundled_case("dct6.toml")).gear(4);
    k.text(c) = hostile;
    const std::string toml = cases::case_to_toml(c);
    model::Case again = cases::load_case_text(toml, "written").gears.front();
    EXPECT_EQ(k.text(again), hostile) << k.path;
    EXPECT_EQ(cases::case_to_toml(again), toml) << k.path;
  }
  EXPECT_GE(free_text_keys, 1);
  // A comment line (a written file's header naming its source) stays one line.
  EXPECT_EQ(common::one_line("my\ncase.toml"), "my\\ncase.toml");
  EXPECT_EQ(common::one_line("a \"b\" c\\d"), "a \"b\" c\\d");
}

TEST(CaseWriter, CaseFilesUseTheShortestExactDigits) {
  const model::Case c = cases::load_case_file(test::bundled_case("dct6.toml")).gear(4);
  const std::string toml = cases::case_to_toml(c);
  EXPECT_NE(toml.find("\nmass_kg = 0.8\n"), std::string::npos) << toml.substr(0, 2000);
  EXPECT_EQ(toml.find("0000000000"), std::string::npos);
  // Read back, written again: the same text (every value kept exactly).
  const model::Case again = cases::load_case_text(toml, "written").gears.front();
  EXPECT_EQ(cases::case_to_toml(again), toml);
  EXPECT_EQ(again.cone.angle_rad, c.cone.angle_rad);
}

// FIPS 180-4's examples (one block, two blocks) and the empty message.
TEST(Sha256, MatchesThePublishedExamples) {
  EXPECT_EQ(report::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(report::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(report::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

// Every JSON names its version, commit, command line, date and the resolved case's hash; the hash
// follows the values, not the text of the file.
TEST(Provenance, EveryJsonSaysWhereItCameFrom) {
  const auto dir = test::scratch_dir("provenance");
  const std::string dct6 = "--case '" + test::bundled_case("dct6.toml").string() + "' ";
  std::set<std::string> hashes;
  for (const std::string args : {"simulate --json", "check --gear 4 --json", "dragmap --gear 4 --speeds 3 --json",
                                 "maps --json", "case check --json", "sweep --param cone.angle_deg --values 7,8 --json",
                                 "whatif --gear 4 --oil-temp 0 --json", "sensitivity --gear 4 --alignments 1 --json"}) {
    const test::CliResult r = test::run_cli(dct6 + args, dir);
    ASSERT_EQ(r.exit_code, 0) << args << r.err;
    const nlohmann::json p = nlohmann::json::parse(r.out).at("provenance");
    EXPECT_EQ(p.at("syncopt_version").get<std::string>().empty(), false) << args;
    EXPECT_FALSE(p.at("git_commit").get<std::string>().empty()) << args;
    EXPECT_NE(p.at("command_line").get<std::string>().find(args.substr(0, args.find(' '))), std::string::npos) << args;
    EXPECT_EQ(p.at("date_utc").get<std::string>().size(), 20u) << "YYYY-MM-DDTHH:MM:SSZ";
    EXPECT_EQ(p.at("case_sha256").get<std::string>().size(), 64u);
    if (args.rfind("simulate", 0) == 0 || args.rfind("maps", 0) == 0 || args.rfind("case", 0) == 0) hashes.insert(p["case_sha256"]);
  }
  EXPECT_EQ(hashes.size(), 1u) << "the same resolved case, the same hash";
  // The same values in another spelling: the same hash; another value: another.
  const std::string text = test::read_text(test::bundled_case("dct6.toml"));
  test::write_text(dir / "respelt.toml", "# the same case, commented\n" + text);
  const auto hash_of = [&](const std::string& args) {
    const test::CliResult r = test::run_cli(args + " simulate --json", dir);
    return nlohmann::json::parse(r.out).at("provenance").at("case_sha256").get<std::string>();
  };
  EXPECT_EQ(hash_of("--case '" + (dir / "respelt.toml").string() + "'"), *hashes.begin());
  EXPECT_NE(hash_of(dct6 + "--set gears.4.cone.angle_deg=7.5"), *hashes.begin());
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace syncopt
