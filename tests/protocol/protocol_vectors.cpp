// Prints docs/protocol.md appendix A (markdown) and tests/protocol/vectors_hex.inc from the
// vectors of vectors.cpp. Usage: protocol_vectors md | protocol_vectors inc
#include <cstdio>
#include <cstring>

#include "tests/protocol/vectors.hpp"

int main(int argc, char** argv) {
  using namespace dz::proto::vectors;
  const bool inc = argc > 1 && std::strcmp(argv[1], "inc") == 0;
  for (const Vector& v : all()) {
    const std::string h = hex(v.bytes);
    if (inc) {
      std::printf("{\"%s\", \"%s\"},\n", v.name.c_str(), h.c_str());
      continue;
    }
    std::printf("### %s\n\n%zu bytes. Decoded: %s.\n\n```\n", v.name.c_str(), v.bytes.size(),
                v.decoded.c_str());
    for (std::size_t i = 0; i < h.size(); i += 2) {  // 16 bytes per line, offset first
      if (i % 32 == 0) std::printf("%04zx:", i / 2);
      std::printf(" %s", h.substr(i, 2).c_str());
      if (i % 32 == 30 || i + 2 == h.size()) std::printf("\n");
    }
    std::printf("```\n\n");
  }
  return 0;
}
