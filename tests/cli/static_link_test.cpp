// The release executable is linked statically (DYNALIST_STATIC_EXE), which is what keeps a
// mid-sized job's peak memory within 3x its dense matrices (docs/performance.md section 5):
// its ELF program headers name no interpreter and no dynamic section. A build that loses the
// static link fails here instead of silently in a benchmark.
#include <elf.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "process.hpp"

namespace dynalist::testing {
namespace {

struct ProgramHeaders {
  bool read = false;
  bool interpreter = false;  // PT_INTERP: the dynamic loader's path
  bool dynamic = false;      // PT_DYNAMIC: shared libraries and relocations to apply
};

ProgramHeaders program_headers(const std::string& path) {
  ProgramHeaders h;
  std::ifstream in(path, std::ios::binary);
  Elf64_Ehdr ehdr{};
  if (!in.read(reinterpret_cast<char*>(&ehdr), sizeof ehdr)) return h;
  if (std::string(reinterpret_cast<const char*>(ehdr.e_ident), SELFMAG) != ELFMAG ||
      ehdr.e_ident[EI_CLASS] != ELFCLASS64 || ehdr.e_phentsize != sizeof(Elf64_Phdr)) {
    return h;
  }
  in.seekg(static_cast<std::streamoff>(ehdr.e_phoff));
  for (int i = 0; i < ehdr.e_phnum; ++i) {
    Elf64_Phdr phdr{};
    if (!in.read(reinterpret_cast<char*>(&phdr), sizeof phdr)) return h;
    h.interpreter = h.interpreter || phdr.p_type == PT_INTERP;
    h.dynamic = h.dynamic || phdr.p_type == PT_DYNAMIC;
  }
  h.read = true;
  return h;
}

TEST(Executable, IsLinkedAsConfigured) {
  const ProgramHeaders h = program_headers(DYNALIST_BINARY);
  ASSERT_TRUE(h.read) << DYNALIST_BINARY << " is not a readable 64-bit ELF file";
  if (DYNALIST_STATIC_EXE) {
    EXPECT_FALSE(h.interpreter) << "the static executable names a dynamic loader";
    EXPECT_FALSE(h.dynamic) << "the static executable has a dynamic section";
  } else {
    EXPECT_TRUE(h.interpreter) << "DYNALIST_STATIC_EXE=OFF, yet no dynamic loader is named";
  }
}

}  // namespace
}  // namespace dynalist::testing
