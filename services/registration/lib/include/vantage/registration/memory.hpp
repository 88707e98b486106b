#pragma once

namespace vantage::registration {

// A registration allocates and frees buffers of tens of megabytes (the map crop, its kd-tree, the scan's stages).
// glibc hands blocks that large to mmap and returns them on free, so every registration faults its buffers in afresh,
// page by page — on a million-point scan that cost more than copying the data. Raising the mmap and trim thresholds
// keeps freed memory in the heap for the next registration. Process-wide: called once by main() of the service and
// of the benchmark, never by the library itself.
void KeepFreedMemoryForReuse();

}  // namespace vantage::registration
