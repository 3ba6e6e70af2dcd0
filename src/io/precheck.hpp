// Checks a model file before Assimp reads it, for the failures Assimp reports badly or not at
// all: a missing, unreadable, empty or non-regular file; binary bytes in a text format; and, for
// the formats whose header declares its sizes (OFF, PLY, binary STL, GLB) or whose last line
// shows it (OBJ, ASCII STL), a truncated file or a header that declares more elements than the
// file can hold (the memory bombs: Assimp's invalid/OutOfMemory.off declares 353,535,235,358
// vertices in 309 bytes and would allocate 16 GB).
#pragma once

#include <shade/shade.hpp>

#include <string>

namespace shade::io {

// Success, or an error whose message says what is wrong without naming the file (the caller
// prefixes the name), e.g. "is truncated: the header declares 8 vertices and 6 faces, the file
// has 5 data lines".
Status precheck_model_file(const std::string& path);

}  // namespace shade::io
