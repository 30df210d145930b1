#include "meshio/huge_pages.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <gnu/libc-version.h>
#include <malloc.h>
#include <unistd.h>
#endif

namespace wvbi {

namespace {

#if defined(__has_feature)
#if __has_feature(address_sanitizer)  // clang says so this way, GCC by __SANITIZE_ADDRESS__
#define WVBI_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(WVBI_ASAN)
constexpr bool sanitized = true;  // the sanitizer's allocator ignores glibc's tunables
#else
constexpr bool sanitized = false;
#endif

constexpr const char* tunable = "glibc.malloc.hugetlb=1";

}  // namespace

bool huge_page_malloc_active() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  return tunables && std::strstr(tunables, tunable);
}

bool huge_page_malloc_useful() {
#if defined(__linux__) && defined(__GLIBC__)
  if (sanitized) return false;
  // The tunable exists from glibc 2.35 on.
  int major = 0, minor = 0;
  if (std::sscanf(gnu_get_libc_version(), "%d.%d", &major, &minor) != 2 || major < 2 || (major == 2 && minor < 35))
    return false;
  // Only "madvise" mode needs asking: "always" gives huge pages anyway, "never" refuses them.
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  const std::string mode((std::istreambuf_iterator<char>(thp)), std::istreambuf_iterator<char>());
  return mode.find("[madvise]") != std::string::npos;
#else
  return false;
#endif
}

void keep_freed_memory_for_reuse() {
#if defined(__linux__) && defined(__GLIBC__)
  if (sanitized) return;
  const char* opt_out = std::getenv("WVBI_MALLOC_REUSE");
  if (opt_out && std::strcmp(opt_out, "0") == 0) return;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_ARENA_MAX, 1);
#endif
}

void use_huge_page_malloc(char** argv) {
  keep_freed_memory_for_reuse();  // in this process and, after an exec, in its new image
#if defined(__linux__) && defined(__GLIBC__)
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current && std::strstr(current, "glibc.malloc.hugetlb")) return;  // already set (or re-executed)
  const char* opt_out = std::getenv("WVBI_HUGEPAGES");
  if (opt_out && std::strcmp(opt_out, "0") == 0) return;
  if (!huge_page_malloc_useful()) return;
  std::string value = current && *current ? std::string(current) + ":" + tunable : std::string(tunable);
  if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: exec failed (no /proc?). Run as is; the setting only affects speed.
  if (current)
    setenv("GLIBC_TUNABLES", current, 1);
  else
    unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

}  // namespace wvbi
