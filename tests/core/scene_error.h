#pragma once
// The message a scene text is refused with, for tests of the parser's messages.

#include <string>

#include "scene/scene_json.h"

namespace a3::test {

/// What parseScene(text) throws as a SceneError ("" if it reads the text).
inline std::string sceneErrorOf(const std::string& text) {
  try {
    parseScene(text, "t.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace a3::test
