// Assimp's assertions, which Debian's build leaves on and which abort() the process on some
// malformed files, turned into exceptions: Assimp::Importer::ReadFile catches them and fails
// with the assertion's text, so a hostile file becomes an error message instead of an abort.
#pragma once

#include <stdexcept>
#include <string>

namespace shade::io {

// What the handler throws: "Assimp assertion failed: <expression> (<file>:<line>)".
class AssimpAssertion : public std::runtime_error {
public:
  explicit AssimpAssertion(const std::string& what) : std::runtime_error(what) {}
};

// True. The importer calls it so that the object file holding the handler is always linked
// into the program (a static library member is linked only when something refers to it).
bool assimp_assertions_throw();

}  // namespace shade::io
