#pragma once
/// The plans a viewer page holds (kleg view, plan.html), read back for the tests.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run_kleg.h"

namespace kleg::test {

/// The text of the page's <script id="kleg-plans"> element as JSON; null when it has none.
inline nlohmann::json plansOf(const std::filesystem::path& page) {
  const std::string html = readText(page);
  const std::string open = "<script id=\"kleg-plans\" type=\"application/json\">";
  const std::size_t start = html.find(open);
  if (start == std::string::npos) return nlohmann::json();
  const std::size_t end = html.find("</script>", start);
  return nlohmann::json::parse(html.substr(start + open.size(), end - start - open.size()));
}

}  // namespace kleg::test
