// passforge's main (src/cmd/main.cpp) under another name, for the bad-input harness to call
// in forked children.
#define main pf_passforge_main
#include "cmd/main.cpp"  // NOLINT(bugprone-suspicious-include)
