// `supportbench report DIR`: DIR/report.html for a whole scene set — the comparison tables,
// a precision-recall scatter per strategy (SVG generated here), and the worst scenes of one
// strategy with their pictures (bench/scene_figures.h: depth and labels beside the colour
// image, every strategy's graph over the image and beside the ground truth on one layout,
// edges judged true, false or missed). Pictures of the worst scenes go to the files folder beside
// the page (DIR/report_files/ by default, or beside `report --out FILE`); everything else is
// inlined, so the page opens offline.
#pragma once

#include <string>
#include <vector>

#include "bench/dataset.h"
#include "bench/scoring.h"

namespace supportbench {

struct ReportOptions {
  int worst = 5;               // worst scenes shown
  std::string focus_strategy;  // whose worst scenes; empty = a10N+UD if scored, else first
  std::string page_name = "report.html";  // a file name (no folder) in report_dir
};

// The folder beside a page that holds its pictures: the page's stem + "_files"
// ("report.html" -> "report_files", as a browser saves a page).
std::string ReportFilesFolder(const std::string& page_name);

// Writes report_dir/page_name (and its files folder beside it); returns the page's path.
std::string WriteSetReport(const std::string& report_dir, const std::vector<SceneData>& scenes,
                           const TableResult& result, const ReportOptions& options,
                           const RunInfo& info);

}  // namespace supportbench
