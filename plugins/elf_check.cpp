#include "plugins/elf_check.hpp"

#include <elf.h>
#include <fcntl.h>
#include <link.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "core/config_error.hpp"

namespace ctrlbench {
namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

bool read_at(int fd, void* out, std::size_t n, off_t at) {
  auto* p = static_cast<char*>(out);
  while (n > 0) {
    const ssize_t k = ::pread(fd, p, n, at);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    at += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

// `offset + count * size` fits in `file_size`, without overflow.
bool within(unsigned long long offset, unsigned long long count, unsigned long long size, unsigned long long file_size) {
  if (offset > file_size) return false;
  return size == 0 || count <= (file_size - offset) / size;
}

}  // namespace

void check_elf_file(const std::string& path) {
  auto fail = [&](const std::string& why) {
    throw ConfigError("plugin " + path + ": not a loadable shared library (" + why + ")");
  };
  const Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};  // O_NONBLOCK: a FIFO does not hang
  if (f.fd < 0) fail(std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) fail(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail("not a regular file");
  const auto size = static_cast<unsigned long long>(st.st_size);

  ElfW(Ehdr) eh{};
  if (!read_at(f.fd, &eh, sizeof eh, 0)) fail("shorter than an ELF header");
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) fail("no ELF magic number");
#if __WORDSIZE == 64
  constexpr unsigned char kClass = ELFCLASS64;
#else
  constexpr unsigned char kClass = ELFCLASS32;
#endif
  if (eh.e_ident[EI_CLASS] != kClass) fail("ELF class of another word size");
  if (eh.e_ident[EI_DATA] != (__BYTE_ORDER == __LITTLE_ENDIAN ? ELFDATA2LSB : ELFDATA2MSB)) fail("ELF of another byte order");
  if (eh.e_type != ET_DYN) fail("ELF type " + std::to_string(eh.e_type) + ", not a shared object");
  if (eh.e_phentsize != sizeof(ElfW(Phdr))) fail("program header size " + std::to_string(eh.e_phentsize));
  if (!within(eh.e_phoff, eh.e_phnum, eh.e_phentsize, size)) {
    fail("truncated: program headers end past the file's " + std::to_string(size) + " bytes");
  }
  if (eh.e_shoff != 0 && !within(eh.e_shoff, eh.e_shnum, eh.e_shentsize, size)) {
    fail("truncated: section headers end past the file's " + std::to_string(size) + " bytes");
  }
  std::vector<ElfW(Phdr)> ph(eh.e_phnum);
  if (!ph.empty() && !read_at(f.fd, ph.data(), ph.size() * sizeof(ElfW(Phdr)), static_cast<off_t>(eh.e_phoff))) {
    fail("cannot read the program headers");
  }
  for (std::size_t i = 0; i < ph.size(); ++i) {
    if (ph[i].p_type != PT_LOAD && ph[i].p_type != PT_DYNAMIC) continue;
    if (!within(ph[i].p_offset, 1, ph[i].p_filesz, size)) {
      fail("truncated: segment " + std::to_string(i) + " ends at byte " +
           std::to_string(static_cast<unsigned long long>(ph[i].p_offset) + ph[i].p_filesz) + ", past the file's " +
           std::to_string(size));
    }
  }
}

}  // namespace ctrlbench
