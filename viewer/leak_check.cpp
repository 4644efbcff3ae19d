// Linked into the programs that draw with VTK (pha-view, viewer_tests) in the sanitizer build
// only (HANIM_SANITIZE): LeakSanitizer's check at exit stops every thread through a tracer, and
// Mesa's llvmpipe threads ending at that moment crash the tracer (SIGSEGV in the tracer after all
// tests passed, seen in the viewer tests). The check at exit is turned off for these programs;
// AddressSanitizer's and UBSan's checks stay on, and every other program keeps the leak check.
extern "C" int __lsan_is_turned_off() { return 1; }
