// The heap of a process that makes one run and ends (the CLI's simulate): grown at once on
// transparent huge pages, so that a long chain's arrays do not fault in page by page.
#pragma once

namespace chainlab {

// A run's arrays (the integrator's stages, the analysis's transforms and curves) come from the
// heap, whose pages the kernel maps at first touch, one fault per 4 KiB: for a long chain
// hundreds, which cost more than its analysis. This grows the heap at once by a large step on
// transparent huge pages (a fault per 2 MiB), from which the arrays below that step then come,
// all threads allocating from one arena. Only advice: without huge pages, or where glibc lays
// the heap out otherwise, it is the usual heap. It keeps up to 2 MiB for good and changes
// malloc's settings for the whole process: call it once, first, in a process that ends after
// its run. (The analysis window has its own mapping, ColumnBlock.)
void growHeapOnHugePages();

}  // namespace chainlab
