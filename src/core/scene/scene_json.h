#pragma once
// Scene files: JSON text ⇄ SceneSpec, with errors that name the file, the field's JSON path,
// what was found and what is expected.

#include <cstddef>
#include <stdexcept>
#include <string>

#include "scene/scene_spec.h"

namespace a3 {

/// A scene file that cannot be used; what() is one line: "FILE: PATH: found X, expected Y".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Limits on scene text: a scene is a few hundred bytes nested four levels deep; the limits
/// keep a hostile file from exhausting memory or (in any code that walks the value) the stack.
inline constexpr std::size_t kMaxSceneBytes = std::size_t(1) << 20;  // 1 MiB
inline constexpr int kMaxSceneDepth = 64;  ///< arrays and objects inside one another

/// Parses scene JSON; source names the text in messages (a file name; control characters are
/// escaped there). Text longer than kMaxSceneBytes, nested deeper than kMaxSceneDepth or
/// holding a NUL byte is a SceneError.
SceneSpec parseScene(const std::string& text, const std::string& source);
/// Reads and parses a scene file: a regular file of at most kMaxSceneBytes (directories,
/// devices and pipes are refused before anything is read).
SceneSpec loadSceneFile(const std::string& path);
/// The complete scene, every default filled in, as JSON that parseScene reads back to the
/// identical simulation (doubles are printed so that they round-trip exactly).
std::string sceneToJson(const SceneSpec& spec);
/// The scene with its cloth at n x n (--size N on a scene file): a constraint's particle keeps
/// its row and column, as a pin does, and one that falls outside the new grid is a SceneError
/// naming the field (as is a pin outside it). Requires a cloth scene.
SceneSpec resizedCloth(const SceneSpec& spec, int n, const std::string& source);

}  // namespace a3
