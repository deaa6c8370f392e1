// One table per concept: every consumer of a table reads it, so a change is one row. Each test
// walks a table's rows and checks each reader against the row, not against a copied list, so a
// row added (or reordered) is checked without editing the test.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "syncopt/apps/cli_common.hpp"
#include "syncopt/cases/case_loader.hpp"
#include "syncopt/cases/case_relations.hpp"
#include "syncopt/cases/case_schema.hpp"
#include "syncopt/constraints/closed_form.hpp"
#include "syncopt/design/gear_optimum.hpp"
#include "syncopt/design/synchroniser_problem.hpp"
#include "syncopt/design/variables.hpp"
#include "syncopt/model/design_variables.hpp"
#include "syncopt/optim/backend.hpp"
#include "syncopt/report/document.hpp"
#include "syncopt/report/results_json.hpp"
#include "syncopt/tests/support/run_cli.hpp"

namespace syncopt {
namespace {

model::Case gear4() { return cases::load_case_file(test::bundled_case("dct6.toml")).gear(4); }

TEST(DesignVariableTable, RowsAreInTheirEnumOrderAndDistinct) {
  std::set<std::string_view> names, keys;
  for (std::size_t i = 0; i < model::kDesignVariableCount; ++i) {
    const model::DesignVariableInfo& v = model::design_variables()[i];
    EXPECT_EQ(model::index_of(v.id), i) << v.name;
    EXPECT_TRUE(names.insert(v.name).second) << v.name;
    EXPECT_TRUE(keys.insert(v.case_key).second) << v.case_key;
    EXPECT_GT(v.si_per_unit, 0) << v.name;
    EXPECT_GT(v.manufacturing_step, 0) << v.name;
    EXPECT_LT(v.range_min, v.range_max) << v.name;
    // The output name ends with the unit, as every key does.
    EXPECT_TRUE(v.name.ends_with("_" + std::string(v.unit))) << v.name;
    EXPECT_TRUE(v.case_key.ends_with("_" + std::string(v.unit))) << v.case_key;
  }
}

TEST(DesignVariableTable, TheSchemaHasEachValueAndBothBoundsWithTheRowsUnitAndRange) {
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    for (std::string_view key : {v.case_key, v.min_key, v.max_key}) {
      const cases::KeySpec* spec = cases::find_key(key);
      ASSERT_NE(spec, nullptr) << key;
      EXPECT_EQ(spec->unit, v.unit) << key;
      EXPECT_EQ(spec->scale, v.si_per_unit) << key;
      EXPECT_EQ(spec->min, v.range_min) << key;
      EXPECT_EQ(spec->min_open, v.range_min_open) << key;
      EXPECT_EQ(spec->max, v.range_max) << key;
    }
    model::Case c = gear4();
    EXPECT_EQ(*cases::find_key(v.case_key)->si(c), model::value_si(c, v.id)) << v.name;
    EXPECT_EQ(*cases::find_key(v.min_key)->si(c), c.bounds.min(v.id)) << v.min_key;
    EXPECT_EQ(*cases::find_key(v.max_key)->si(c), c.bounds.max(v.id)) << v.max_key;
  }
}

TEST(DesignVariableTable, TheLoaderRefusesEachRowsCrossedBoundsByItsUpperKey) {
  const model::Case c = gear4();
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    const double lower_in_unit = c.bounds.min(v.id) / v.si_per_unit;
    const std::string crossed = std::string(v.max_key) + "=" + std::to_string(lower_in_unit * 0.5);
    try {
      cases::load_case_file(test::bundled_case("dct6.toml"), {crossed});
      ADD_FAILURE() << crossed << " was accepted";
    } catch (const cases::CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(v.max_key)), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("the upper bound is below the lower bound"), std::string::npos) << e.what();
    }
  }
}

TEST(DesignVariableTable, GeometryBoundsEachRowWithAUnitGradient) {
  const std::vector<constraints::ConstraintResult> terms = constraints::geometry_terms(gear4());
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    for (const char* side : {"_min", "_max"}) {
      const std::string condition = std::string(v.condition) + side;
      const auto t = std::find_if(terms.begin(), terms.end(), [&](const auto& r) { return r.condition == condition; });
      ASSERT_NE(t, terms.end()) << condition;
      EXPECT_EQ(t->unit, v.si_unit) << condition;
      ASSERT_TRUE(t->gradient) << condition;
      for (const model::DesignVariableInfo& w : model::design_variables())
        EXPECT_EQ((*t->gradient)[w.id] != 0, w.id == v.id) << condition << " d/d " << w.name;
    }
  }
}

TEST(DesignVariableTable, TheOptimisersVariablesAndTheJsonAreTheRowsInOrder) {
  const model::Case c = gear4();
  const design::SynchroniserProblem problem(c, c.cone.count, design::Objective::Design, 1);
  const std::vector<optim::Variable> variables = problem.variables();
  ASSERT_EQ(variables.size(), model::kDesignVariableCount);
  const nlohmann::json json = report::design_json(problem.start(), c.cone.count);
  EXPECT_EQ(json.size(), model::kDesignVariableCount + 1); // and the cone count
  for (const model::DesignVariableInfo& v : model::design_variables()) {
    const optim::Variable& x = variables[model::index_of(v.id)];
    EXPECT_EQ(x.name, v.name);
    EXPECT_EQ(x.unit, v.unit);
    EXPECT_DOUBLE_EQ(x.lower, c.bounds.min(v.id) / v.si_per_unit) << v.name;
    EXPECT_DOUBLE_EQ(x.upper, c.bounds.max(v.id) / v.si_per_unit) << v.name;
    EXPECT_DOUBLE_EQ(x.start, model::value_si(c, v.id) / v.si_per_unit) << v.name;
    EXPECT_EQ(json.at(std::string(v.name)).get<double>(), problem.start()[model::index_of(v.id)]) << v.name;
    // Writing one variable changes that field of the case and no other.
    std::vector<double> moved = problem.start();
    moved[model::index_of(v.id)] += v.manufacturing_step;
    const model::Case d = design::with_geometry(c, moved);
    for (const model::DesignVariableInfo& w : model::design_variables())
      EXPECT_EQ(model::value_si(d, w.id) != model::value_si(c, w.id), w.id == v.id) << v.name << " moved " << w.name;
  }
}

TEST(BackendTable, NamesChoicesDispatchAndVersionsComeFromTheTable) {
  const std::vector<optim::BackendInfo>& table = optim::backends();
  ASSERT_FALSE(table.empty());
  std::vector<std::string> names;
  std::string versions;
  for (const optim::BackendInfo& b : table) {
    EXPECT_EQ(&optim::info_of(b.id), &b) << b.name;
    EXPECT_EQ(optim::name_of(b.id), b.name);
    EXPECT_EQ(optim::parse_backend(b.name), b.id) << b.name;
    EXPECT_EQ(design::options_from_words(b.name, "", "", "design").backends, std::vector<optim::Backend>{b.id});
    EXPECT_NE(b.solve, nullptr) << b.name;
    EXPECT_FALSE(b.summary.empty()) << b.name;
    EXPECT_NE(optim::backend_versions().find(b.version()), std::string::npos) << b.name;
    for (std::string_view a : b.algorithms) EXPECT_EQ(design::options_from_words(b.name, a, "", "design").algorithm, a) << a;
    if (b.algorithms.empty()) {
      EXPECT_THROW(design::options_from_words(b.name, "slsqp", "", "design"), std::invalid_argument) << b.name;
    }
    names.emplace_back(b.name);
  }
  EXPECT_EQ(optim::backend_names(), names);
  std::vector<std::string> choices = names;
  choices.emplace_back("both");
  EXPECT_EQ(design::solver_words(), choices);
  EXPECT_EQ(design::options_from_words("both", "", "", "design").backends.size(), table.size());
  EXPECT_THROW(design::options_from_words("simplex", "", "", "design"), std::invalid_argument);
}

TEST(BackendTable, TheCliOffersTheTablesNames) {
  const std::filesystem::path dir = test::scratch_dir("backend_table");
  const test::CliResult r = test::run_cli("optimise --solver simplex", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const std::string& name : design::solver_words()) EXPECT_NE(r.err.find(name), std::string::npos) << name << "\n" << r.err;
}

// The report is one document rendered twice: every text of every kind of block reaches both
// renderings, escaped for each.
TEST(ReportDocument, EveryBlockReachesMarkdownAndHtmlEscapedForEach) {
  using namespace report;
  Document d;
  d.title = "t<1>";
  Section title;
  title.level = 1;
  title.id = "verdict";
  title.css = "banner";
  title.title = {plain("Report title")};
  title.blocks = {paragraph({plain("para "), code("a|b"), plain(" "), bold("loud"), plain(" "), link("manual", "file:///m.md")}, "verdict"),
                  bullets({{plain("first item")}, {plain("x < y")}}, "fixes")};
  Section body;
  body.title = {plain("Body")};
  body.page_break = false;
  body.blocks = {heading({plain("Sub heading")}, "sub"),
                 paragraph({bold("Warning:"), plain(" cold")}, "warning", "cold-warning"),
                 table({text_cell("name"), number_cell("margin")}, {{text_cell({code("key|pipe")}), number_cell("-1.0 %", report::Tone::Bad)}}),
                 definitions({{text_cell("term"), text_cell("meaning & more")}}, "prov"),
                 figure(3, "<svg id=\"gnuplot_canvas\"></svg>", "fig03.svg", {plain("Caption text.")}),
                 code_block({"line <one>", "line two"})};
  d.sections = {title, body};
  const std::string md = to_markdown(d), html = to_html(d);
  for (const std::string text : {"Report title", "para ", "loud", "first item", "Body", "Sub heading", "Warning:", " cold", "name", "margin",
                                 "-1.0 %", "term", "Caption text.", "line two"}) {
    EXPECT_NE(md.find(text), std::string::npos) << text << "\n" << md;
    EXPECT_NE(html.find(text), std::string::npos) << text << "\n" << html;
  }
  // Markdown: its own marks; a '|' inside a table cell escaped, outside kept.
  for (const std::string mark : {"# Report title", "## Body", "### Sub heading", "`a|b`", "**loud**", "[manual](file:///m.md)", "- first item",
                                 "> **Warning:** cold", "| `key\\|pipe` | -1.0 % |", "|---|---|", "![Figure 3](fig03.svg)",
                                 "**Figure 3.** Caption text.", "```\nline <one>\nline two\n```"})
    EXPECT_NE(md.find(mark), std::string::npos) << mark << "\n" << md;
  // HTML: escaped text, the attributes given, the figure's ids prefixed.
  for (const std::string mark : {"<title>t&lt;1&gt;</title>", "<section id=\"verdict\" class=\"banner\">\n<h1>Report title</h1>",
                                 "<p class=\"verdict\">para <code>a|b</code> <b>loud</b> <a href=\"file:///m.md\">manual</a></p>",
                                 "<ul class=\"fixes\">\n<li>first item</li>\n<li>x &lt; y</li>", "<h2 style=\"break-before:auto\">Body</h2>",
                                 "<h3 id=\"sub\">Sub heading</h3>", "<p id=\"cold-warning\" class=\"warning\"><b>Warning:</b> cold</p>",
                                 "<th class=\"l\">name</th><th>margin</th>", "<td class=\"l\"><code>key|pipe</code></td><td class=\"bad\">-1.0 %</td>",
                                 "<dl class=\"prov\"><dt>term</dt><dd>meaning &amp; more</dd></dl>", "<figure id=\"figure-3\"><svg id=\"f3-gnuplot_canvas\">",
                                 "<figcaption><b>Figure 3.</b> Caption text.</figcaption></figure>", "<pre>line &lt;one&gt;\nline two\n</pre>"})
    EXPECT_NE(html.find(mark), std::string::npos) << mark << "\n" << html;
  EXPECT_EQ(html.rfind("</body></html>\n"), html.size() - 15);
}

// The relations between keys are one table, applied by the loader and to a Case built in code.
TEST(CaseRelations, TheLoaderAndValidateApplyTheSameTable) {
  ASSERT_FALSE(cases::case_relations().empty());
  for (const cases::Relation& r : cases::case_relations()) {
    EXPECT_FALSE(r.rule.empty());
    EXPECT_NE(r.check, nullptr) << r.rule;
  }
  for (const char* file : {"dct6.toml", "paper_4th_gear.toml"})
    for (const model::Case& c : cases::load_case_file(test::bundled_case(file)).gears) {
      EXPECT_TRUE(cases::violations_of(c).empty()) << file << " gear " << c.gear.number;
      EXPECT_NO_THROW(cases::validate(c, file)) << file << " gear " << c.gear.number;
    }
  // A relation broken in code: the same key and words as the loader gives for the file.
  model::Case c = gear4();
  c.cone.friction_static = 0.5 * c.cone.friction_dynamic;
  std::string from_code;
  try {
    cases::validate(c, "built in code");
    ADD_FAILURE() << "static friction below dynamic was accepted";
  } catch (const cases::CaseError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].location, "built in code");
    EXPECT_EQ(e.diagnostics()[0].key, "cone.friction_static");
    from_code = e.diagnostics()[0].message;
  }
  try {
    cases::load_case_file(test::bundled_case("dct6.toml"), {"cone.friction_static=" + std::to_string(c.cone.friction_static)});
    ADD_FAILURE() << "the loader accepted it";
  } catch (const cases::CaseError& e) {
    ASSERT_FALSE(e.diagnostics().empty());
    EXPECT_EQ(e.diagnostics()[0].message, from_code);
  }
}

TEST(CaseRelations, ValidateChecksEachKeysRangeOfACaseBuiltInCode) {
  model::Case c = gear4();
  c.cone.angle_rad = 50 * model::kPi / 180; // the schema accepts [1, 45] deg
  c.chamfer.teeth = 0;                      // an integer below its range
  try {
    cases::validate(c, "built in code");
    ADD_FAILURE() << "accepted";
  } catch (const cases::CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cone.angle_deg"), std::string::npos) << what;
    EXPECT_NE(what.find("value 50 deg is outside the accepted range [1, 45] deg"), std::string::npos) << what;
    EXPECT_NE(what.find("chamfer.teeth"), std::string::npos) << what;
  }
  // On the range's end, after SI and back: accepted.
  c = gear4();
  c.cone.angle_rad = 45 * (model::kPi / 180.0);
  EXPECT_NO_THROW(cases::validate(c, "built in code"));
}

// The optimiser's options are typed in the library and check themselves; the words a user types
// (CLI, Python) are read into them by one function.
TEST(TypedOptions, OptimiseOptionsCheckThemselvesAndReadTheUsersWords) {
  design::OptimiseOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid(&error)) << error;
  o.starts = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error, "starts 0 is outside [1, " + std::to_string(design::kMaxStarts) + "]");
  o = {};
  o.cone_counts = {1, 4};
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error, "cones 4 is outside [1, 3]");
  o = {};
  o.max_evaluations = design::kMaxEvaluations + 1;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("max_evaluations"), std::string::npos) << error;

  const design::OptimiseOptions words = design::options_from_words("nlopt", "slsqp", "auto", "worst");
  EXPECT_EQ(words.backends, std::vector<optim::Backend>{optim::Backend::NLopt});
  EXPECT_EQ(words.algorithm, "slsqp");
  EXPECT_EQ(words.cone_counts, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(words.objective, design::Objective::Worst);
  EXPECT_TRUE(design::options_from_words("both", "", "", "design").cone_counts.empty()); // the case's
  EXPECT_EQ(design::options_from_words("ipopt", "", "2", "mean").cone_counts, std::vector<int>{2});
  auto refused = [](std::string_view solver, std::string_view algorithm, std::string_view cones, std::string_view objective) {
    try {
      design::options_from_words(solver, algorithm, cones, objective);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refused("nlopt", "mma", "", "design"), "algorithm 'mma': not one of '', 'cobyla', 'slsqp', 'isres'");
  EXPECT_EQ(refused("nlopt", "", "4", "design"), "cones '4': not one of '', '1', '2', '3', 'auto'");
  EXPECT_EQ(refused("nlopt", "", "", "fastest"), "objective 'fastest': not one of 'design', 'mean', 'worst'");
  EXPECT_NE(refused("simplex", "", "", "design").find("'both'"), std::string::npos);
}

} // namespace
} // namespace syncopt
