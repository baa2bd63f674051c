#include "reports/page/html_text.hpp"

namespace ctrlbench::report {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string figure_tag(const std::string& file, const std::string& alt) {
  return "<figure><img src=\"fig/" + file + "\" alt=\"" + html_escape(alt) + "\"></figure>";
}

}  // namespace ctrlbench::report
