#include "hud_text.h"

#include <GL/gl.h>
#include <stb/stb_easy_font.h>

#include <vector>

namespace a3::render {

void hudLine(const std::string& line, float x, float y) {
  // stb_easy_font: quads of 4 vertices, 16 bytes each (x, y, z floats and a colour).
  static std::vector<char> buffer(1 << 16);
  std::vector<char> text(line.begin(), line.end());
  text.push_back('\0');
  const int quads = stb_easy_font_print(x, y, text.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size()));
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 16, buffer.data());
  glDrawArrays(GL_QUADS, 0, quads * 4);
  glDisableClientState(GL_VERTEX_ARRAY);
}

int hudWidth(const std::string& line) {
  std::vector<char> text(line.begin(), line.end());
  text.push_back('\0');
  return stb_easy_font_width(text.data());
}

}  // namespace a3::render
