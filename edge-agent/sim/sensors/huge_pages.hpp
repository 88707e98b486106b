#pragma once

#include <cstddef>

namespace vantage::sim {

// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with huge pages. A sweep writes hundreds
// of megabytes of fresh memory, and faulting it in 4 KiB at a time costs more than casting the rays (in a virtual
// machine above all). Only a hint: where huge pages are not available, nothing changes.
void AdviseHugePages(void* data, std::size_t bytes);

}  // namespace vantage::sim
