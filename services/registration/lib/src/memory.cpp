#include "vantage/registration/memory.hpp"

#include <malloc.h>

namespace vantage::registration {

void KeepFreedMemoryForReuse() {
  constexpr int kOneGigabyte = 1 << 30;
  mallopt(M_MMAP_THRESHOLD, kOneGigabyte);
  mallopt(M_TRIM_THRESHOLD, kOneGigabyte);
}

}  // namespace vantage::registration
