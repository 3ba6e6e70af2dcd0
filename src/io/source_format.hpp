// The file format a model came from, decided by its extension: a few conventions (spot cone
// angles, camera fields, light colours) differ between Assimp's importers and are undone per
// format (light_map.hpp, framing.hpp).
#pragma once

#include <string>
#include <string_view>

namespace shade::io {

enum class SourceFormat { Gltf, Collada, Fbx, Blend, ThreeDs, Ase, X3d, Obj, Ply, Stl, Off, Other };

// By the extension, case-insensitive (".glb" and ".gltf" are Gltf, ".dae" and ".zae" Collada).
SourceFormat format_from_path(std::string_view path);
const char* to_string(SourceFormat format);

// The lower-cased extension without the dot ("" when there is none).
std::string lower_extension(std::string_view path);

}  // namespace shade::io
