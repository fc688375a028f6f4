// The comparison table as people and machines read it: Markdown (paper Table I layout),
// CSV (one row per input kind, scene and strategy) and versioned JSON with sorted keys.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "bench/scoring.h"

namespace supportbench {

enum class TableLayout {
  kAuto,     // wide up to max_wide_scenes scenes, compact beyond
  kWide,     // paper Table I: rows strategy x Prec/Rec, one column per scene, then Mean
  kCompact,  // one row per strategy: means, micro and closure scores
};
// Parses "auto", "wide", "compact"; throws std::invalid_argument naming the value.
TableLayout ParseTableLayout(const std::string& text);

struct MarkdownOptions {
  TableLayout layout = TableLayout::kAuto;
  int max_wide_scenes = 12;
  // The caption in place of the robot tables when no robot executor ran, shown in italics.
  std::string robot_off_caption = "Robot scoring: off.";
  // The compact layout's closing note: where the per-scene values are.
  std::string per_scene_hint = "Per-scene values: in the CSV table (or the wide layout).";
};

// Every input kind's tables, with headings, ready for stdout.
std::string TableMarkdown(const TableResult& result, const MarkdownOptions& options = {});

// Header plus one row per (input, scene, strategy); robot columns only if an executor ran.
std::string TableCsv(const TableResult& result);

// {"format": "supportbench.table", "version": 1, "gt": .., "strategy_order": [..],
//  "oracle": {"strategies": {name: {mean_precision, ...}}, "scenes": [..]}, "perceived": ..}
std::string TableJson(const TableResult& result);

// Formats a fraction with two decimals ("0.83"), as in the paper.
std::string Fraction2(double value);

// The robot table's rows: each strategy's summed score, then the bound rows.
std::vector<std::pair<std::string, RobotScore>> RobotRows(const InputTable& table);

// Where a robot column is shown, as bits: the Markdown tables and the report's HTML table
// show the columns with a header; CSV and JSON show every column marked for them.
enum RobotColumnShown : unsigned {
  kRobotCsv = 1u << 0,               // CSV header "robot_<key>"
  kRobotJson = 1u << 1,              // JSON key <key> (an outcome: under "outcomes", by name)
  kRobotMarkdownOutcomes = 1u << 2,  // Markdown's first robot table: outcomes
  kRobotMarkdownSafety = 1u << 3,    // Markdown's second robot table: safety
  kRobotHtml = 1u << 4,              // the report's robot table
  kRobotMarkdownHazards = 1u << 5,   // Markdown's third robot table: hazards by kind, costs
};

// One column of the robot table, named once for every output: a column added to
// RobotColumns() appears in the Markdown, CSV, JSON and HTML outputs that it is shown in.
struct RobotColumn {
  const char* key;     // CSV "robot_<key>" and JSON key, snake case
  const char* header;  // Markdown and HTML header; "" when shown to machines only
  int (*count)(const RobotScore&);
  // The denominator of a rate: people see "n/d (p %)"; null: the count alone.
  int (*of)(const RobotScore&);
  unsigned shown;  // RobotColumnShown bits
  // An outcome count: JSON writes it under "outcomes" as RobotOutcomeName(outcome).
  std::optional<RobotOutcome> outcome;
};

// Every robot column in CSV order (RobotScore's field order, the outcomes in enum order).
const std::vector<RobotColumn>& RobotColumns();

// A column's value as people read it: "n/d (p %)" ("n/0" without a denominator) or the count.
std::string RobotCell(const RobotColumn& column, const RobotScore& score);

}  // namespace supportbench
