#pragma once
// Big buffers filled once right after allocation (a deck's text, node and element arrays,
// sparse matrices, Lanczos bases, mode matrices) are faulted in page by page, and on virtual
// machines a 4 KiB first-touch fault can cost more than the arithmetic that fills the page
// (figures in docs/performance.md). Asking the kernel for transparent huge pages on such a range
// makes 512 times fewer faults. A hint only: no effect where THP is off. Call before first write.

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace wvbi {

// The same for every allocation of the process: glibc's malloc asks for transparent huge pages
// when started with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (glibc ≥ 2.35), and tunables are read
// only at start-up. Called first thing in main(): if the kernel's THP mode is "madvise" and the
// tunable is not set yet, sets it and re-executes the program in place (same pid, arguments and
// environment otherwise); docs/performance.md has what it costs and gains. Returns normally when nothing is to be done, under
// AddressSanitizer, on exec failure, or with WVBI_HUGEPAGES=0 in the environment.
// It also calls keep_freed_memory_for_reuse().
void use_huge_page_malloc(char** argv);
// glibc's defaults give blocks of 128 KiB to 32 MiB back to the kernel when they are freed
// (munmap, or trimming the heap's top beyond twice the dynamic mmap threshold) and give each
// thread its own arena, so the solver's per-window matrices of a few MB came back as fresh
// pages, each zeroed by the kernel again: 21-25 % of a 16k deck's modal run, and of a 166k
// deck's. This keeps them: blocks below 32 MiB come from the heap (M_MMAP_THRESHOLD), up to
// 64 MiB of free heap top stays mapped (M_TRIM_THRESHOLD), one arena for all threads
// (M_ARENA_MAX, so a block freed by one worker serves the next, and no per-thread heap holds
// its own free memory). Figures in docs/performance.md ("Modal basis"). Call before any thread
// starts; not under sanitizers; WVBI_MALLOC_REUSE=0 leaves glibc's defaults.
void keep_freed_memory_for_reuse();
// Whether this machine supports it (glibc, kernel THP mode, no sanitizer); the environment
// (GLIBC_TUNABLES, WVBI_HUGEPAGES) is not considered.
bool huge_page_malloc_useful();
// Whether this process runs with the huge-page malloc (GLIBC_TUNABLES has the tunable).
bool huge_page_malloc_active();

inline void advise_huge_pages(const void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(huge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// A dense Eigen matrix/vector of doubles just sized.
template <class Dense>
void advise_huge_pages(const Dense& m) {
  advise_huge_pages(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
}

// The value and index arrays of a compressed Eigen sparse matrix just sized by resizeNonZeros().
template <class Sparse>
void advise_huge_pages_sparse(Sparse& m) {
  const auto nnz = static_cast<std::size_t>(m.data().allocatedSize());
  advise_huge_pages(m.valuePtr(), nnz * sizeof(double));
  advise_huge_pages(m.innerIndexPtr(), nnz * sizeof(int));
}

// std::vector::reserve(n), with the new storage advised.
template <class Vector>
void reserve_huge(Vector& v, std::size_t n) {
  if (n <= v.capacity()) return;
  v.reserve(n);
  advise_huge_pages(v.data(), v.capacity() * sizeof(typename Vector::value_type));
}

}  // namespace wvbi
