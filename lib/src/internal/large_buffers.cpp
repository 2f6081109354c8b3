#include "internal/large_buffers.h"

#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace featurelines::detail {

void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t(1) << 21;
  if (data == nullptr || bytes < 2 * kHugePage) return;
  const std::uintptr_t begin = (std::uintptr_t(data) + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (std::uintptr_t(data) + bytes) & ~(kHugePage - 1);
  // The result is ignored on purpose: a refused hint only leaves the 4 KiB pages.
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace featurelines::detail
