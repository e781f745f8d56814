#pragma once
// Scene files: JSON text ⇄ SceneSpec, with errors that name the file, the field's JSON path,
// what was found and what is expected.

#include <stdexcept>
#include <string>

#include "a3/scene_spec.h"

namespace a3 {

/// A scene file that cannot be used; what() is one line: "FILE: PATH: found X, expected Y".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses scene JSON; source names the text in messages (a file name).
SceneSpec parseScene(const std::string& text, const std::string& source);
/// Reads and parses a scene file.
SceneSpec loadSceneFile(const std::string& path);
/// The complete scene, every default filled in, as JSON that parseScene reads back to the
/// identical simulation (doubles are printed so that they round-trip exactly).
std::string sceneToJson(const SceneSpec& spec);

}  // namespace a3
