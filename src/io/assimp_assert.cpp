// Defines Assimp::aiAssertViolation in our program. libassimp calls it through the dynamic
// symbol table, so this definition interposes the library's own (which prints and aborts); it
// throws instead. Assimp >= 5.3 has setAiAssertHandler for this; Debian 12 ships 5.2.5.
#include "io/assimp_assert.hpp"

#include <string>

namespace Assimp {

// <assimp/ai_assert.h> declares it only when ASSIMP_BUILD_DEBUG is defined, as it was when
// Debian built the library (the symbol is in libassimp.so.5); same signature.
void aiAssertViolation(const char* failed_expression, const char* file, int line);

void aiAssertViolation(const char* failed_expression, const char* file, int line) {
  throw shade::io::AssimpAssertion(std::string("Assimp assertion failed: ") +
                                   (failed_expression ? failed_expression : "?") + " (" +
                                   (file ? file : "?") + ":" + std::to_string(line) + ")");
}

}  // namespace Assimp

namespace shade::io {

bool assimp_assertions_throw() { return true; }

}  // namespace shade::io
