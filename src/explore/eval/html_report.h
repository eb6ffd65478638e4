#pragma once
// report.html: the interactive report of an explore eval run (docs/REPORT.md, web/FORMAT.md). The
// results table and curves come from results.json; with episodes.jsonl, every recorded episode is
// re-run (and checked against its record) to trace what the robot knew at each step, and written as
// one lazily loaded data file per episode and per world beside the page.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "explore/policy/policy.h"

namespace explore {

struct HtmlReportOutcome {
  bool written = false;
  std::string skipped;  ///< why nothing was written (the page was not built), if so
  std::size_t episodes = 0, worlds = 0;
  std::size_t largest_episode_bytes = 0;  ///< the biggest report/episodes/*.js file
  std::size_t episode_bytes = 0;          ///< all episode files together
  std::size_t page_bytes = 0;             ///< report.html
};

/// Writes run_dir/report.html and run_dir/report/ for the explore eval run in `run_dir`: with
/// `episodes`, the viewer of every episode of run_dir/episodes.jsonl (which must exist), else the table
/// and the curves only. Episodes run on `threads` threads (0 = all cores); the files do not depend on
/// the thread count. `progress(done, total)` follows the instances. Throws InputError naming the file
/// for a missing or malformed results.json or episodes.jsonl, and for an episode that does not
/// reproduce its record. The run's policies are made from `registry` (the one the run used).
HtmlReportOutcome write_html_report(const std::string& run_dir, std::shared_ptr<const PolicyRegistry> registry,
                                    bool episodes, int threads,
                                    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace explore
