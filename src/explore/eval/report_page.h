#pragma once
// The HTML report's page: web/ built by esbuild at build time (web/build.mjs) into one template with
// its scripts and styles inlined, embedded here by CMake (cmake/embed_text.cmake). A build without
// node (or without `npm ci` in web/) embeds none, and the report is skipped with the reason.
#include <string_view>

namespace explore {

/// The page with exactly one "@EXPLORE_DATA@" where the run's summary goes; empty when not built.
std::string_view report_page_template();

/// Why the template is empty (for the one-line notice); empty when it is not.
std::string_view report_page_missing_reason();

}  // namespace explore
