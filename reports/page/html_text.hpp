#pragma once
/// @file
/// The page's HTML text: escaping, and the tag that places a figure.

#include <string>

namespace ctrlbench::report {

/// `s` with < > & " as entities, for an element's text or an attribute in double quotes.
std::string html_escape(const std::string& s);

/// `<figure><img src="fig/FILE" alt="ALT"></figure>`, `alt` escaped.
std::string figure_tag(const std::string& file, const std::string& alt);

}  // namespace ctrlbench::report
