// The comparison table as people and machines read it: Markdown (paper Table I layout),
// CSV (one row per input kind, scene and strategy) and versioned JSON with sorted keys.
#pragma once

#include <string>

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

}  // namespace supportbench
