#include <sstream>

#include "reports/page/page_parts.hpp"

namespace ctrlbench::report {

std::string page_document(const std::string& body) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ctrlbench report</title>\n<style>\n"
     << "body{font-family:Helvetica,Arial,sans-serif;margin:2em;max-width:1100px;color:#222}\n"
     << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}\n"
     << "td:first-child{text-align:left}tr.diverged,tr.error,tr.crashed,tr.timeout{background:#fde2e2}\n"
     << "td.misses{color:#b00}td.meets{color:#070}.swatch{display:inline-block;width:12px;height:12px;margin-right:6px}\n"
     << "figure{margin:0.5em 0}img{max-width:100%}pre{background:#f6f6f6;padding:1em;overflow:auto}\n"
     << ".panels{display:grid;grid-template-columns:1fr 1fr;gap:0 1em}\n"
     << "</style></head><body>\n" << body
     << "<script>\n// Reports, for a headless browser, whether every figure decoded.\nwindow.addEventListener('load', () => {\n"
     << "  const imgs = [...document.images];\n  const bad = imgs.filter(i => !i.complete || i.naturalWidth === 0).length;\n"
     << "  document.title = 'ctrlbench report: ' + imgs.length + ' figures, ' + bad + ' not decoded';\n});\n</script>\n"
     << "</body></html>\n";
  return os.str();
}

}  // namespace ctrlbench::report
