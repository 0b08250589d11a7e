// The executable is linked as Debian links programs: dynamically, and against LAPACK and BLAS
// by their sonames (liblapack.so.3, libblas.so.3), which the loader finds through the links
// update-alternatives keeps, so that the system chooses the implementation (OpenBLAS, the
// reference one, BLIS, ...). A build that links statically, or OpenBLAS by its own name,
// fails here.
#include <elf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "process.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

struct Linkage {
  bool read = false;
  bool interpreter = false;         // PT_INTERP: the dynamic loader's path
  std::vector<std::string> needed;  // DT_NEEDED: the shared libraries, by soname
};

template <class T>
bool at(const std::string& file, std::size_t offset, T& out) {
  if (offset > file.size() || file.size() - offset < sizeof(T)) return false;
  std::copy_n(file.data() + offset, sizeof(T), reinterpret_cast<char*>(&out));
  return true;
}

Linkage linkage(const std::string& path) {
  Linkage l;
  const std::string file = read_text(path);
  Elf64_Ehdr ehdr{};
  if (!at(file, 0, ehdr)) return l;
  const std::string magic(reinterpret_cast<const char*>(ehdr.e_ident), SELFMAG);
  if (magic != ELFMAG || ehdr.e_ident[EI_CLASS] != ELFCLASS64) return l;
  for (std::size_t i = 0; i < ehdr.e_phnum; ++i) {
    Elf64_Phdr phdr{};
    if (!at(file, ehdr.e_phoff + i * sizeof phdr, phdr)) return l;
    l.interpreter = l.interpreter || phdr.p_type == PT_INTERP;
  }
  std::vector<Elf64_Shdr> sections(ehdr.e_shnum);
  for (std::size_t i = 0; i < sections.size(); ++i) {
    if (!at(file, ehdr.e_shoff + i * sizeof(Elf64_Shdr), sections[i])) return l;
  }
  for (const auto& s : sections) {
    if (s.sh_type != SHT_DYNAMIC || s.sh_link >= sections.size()) continue;
    const Elf64_Shdr& strings = sections[s.sh_link];  // .dynstr
    for (std::size_t off = 0; off + sizeof(Elf64_Dyn) <= s.sh_size; off += sizeof(Elf64_Dyn)) {
      Elf64_Dyn d{};
      if (!at(file, s.sh_offset + off, d)) return l;
      if (d.d_tag == DT_NEEDED && strings.sh_offset + d.d_un.d_val < file.size()) {
        l.needed.emplace_back(file.c_str() + strings.sh_offset + d.d_un.d_val);
      }
    }
  }
  l.read = true;
  return l;
}

// Where the loader finds `soname` for `binary`: ldd's "soname => /path (0x...)".
std::string resolved(const std::string& binary, const std::string& soname) {
  const std::string cmd = "ldd '" + binary + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(cmd.c_str(), "r"), ::pclose);
  if (!pipe) return {};
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe.get())) out += buf;
  const std::string key = soname + " => ";
  const auto at_key = out.find(key);
  if (at_key == std::string::npos) return {};
  const auto start = at_key + key.size();
  return out.substr(start, out.find(' ', start) - start);
}

TEST(Executable, IsLinkedDynamicallyAgainstTheSystemLapackAndBlas) {
  const Linkage l = linkage(DYNALIST_BINARY);
  ASSERT_TRUE(l.read) << DYNALIST_BINARY << " is not a readable 64-bit ELF file";
  EXPECT_TRUE(l.interpreter) << "no dynamic loader named: the executable is linked statically";
  auto needs = [&](const std::string& soname) {
    return std::find(l.needed.begin(), l.needed.end(), soname) != l.needed.end();
  };
  EXPECT_TRUE(needs("liblapack.so.3"));
  EXPECT_TRUE(needs("libblas.so.3"));
  EXPECT_TRUE(needs("libstdc++.so.6"));
  for (const auto& n : l.needed) {
    EXPECT_EQ(n.find("openblas"), std::string::npos)
        << n << ": OpenBLAS by its own name, which update-alternatives cannot swap";
  }
}

TEST(Executable, FindsLapackAndBlasThroughUpdateAlternatives) {
  for (const std::string soname : {"liblapack.so.3", "libblas.so.3"}) {
    fs::path p = resolved(DYNALIST_BINARY, soname);
    ASSERT_FALSE(p.empty()) << "ldd does not resolve " << soname;
    bool alternative = false;
    for (int hop = 0; hop < 10 && fs::is_symlink(p); ++hop) {
      const fs::path target = fs::read_symlink(p);
      p = target.is_absolute() ? target : p.parent_path() / target;
      alternative = alternative || p.parent_path() == "/etc/alternatives";
    }
    EXPECT_TRUE(alternative) << soname << " is not chosen by update-alternatives (it is " << p
                             << ")";
  }
}

}  // namespace
}  // namespace dynalist::testing
