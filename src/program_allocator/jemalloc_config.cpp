// The programs' allocator settings: jemalloc, linked into `quadgrasp` and the benchmarks when
// the CMake option QUADGRASP_JEMALLOC is on (the default; not under the sanitizers, which
// bring their own malloc). The library calls the standard allocation functions and does not
// depend on it.
//
// Why: on the virtual machines this is developed and tested on, the first touch of a fresh
// 4 KiB page costs about 9 us. A 16k-face plan touches some 3,900 pages (36 ms of system time
// in a 0.13 s run), a 1M-face plan some 209,000 (1.3 s). With transparent huge pages one
// fault maps 2 MiB. glibc's malloc asks for huge pages only when the environment says so
// before the program starts (GLIBC_TUNABLES=glibc.malloc.hugetlb=1); jemalloc reads its
// options from the symbol below at its first allocation (jemalloc(3), "malloc_conf").
// Measurements: docs/profile.md, "Memory: jemalloc on transparent huge pages".
//
// thp:always: madvise(MADV_HUGEPAGE) on every arena extent, so the kernel backs them with
// huge pages where transparent huge pages are in "madvise" mode (Debian's default).
// metadata_thp:always: jemalloc's own metadata too.
// The decay of freed pages stays jemalloc's default (kept about 10 s for reuse): returning
// them at once (dirty_decay_ms:0) saved 15-25 MB at 1M faces and cost half again the time at
// 16k and 100k faces, the pages being faulted in again.
extern "C" {
extern const char* malloc_conf;
const char* malloc_conf = "thp:always,metadata_thp:always";
}
