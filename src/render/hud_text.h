#pragma once
// One line of text with stb_easy_font, in font units of the current pixel projection.

#include <string>

namespace a3::render {

/// Draws line at (x, y) (its top-left corner) in the current colour.
void hudLine(const std::string& line, float x, float y);
/// The width of line in font units.
int hudWidth(const std::string& line);

}  // namespace a3::render
