# The sanitizers' run-time options for the sanitizer build (tools/sanitizer-build.sh),
# sourced by the scripts that run its programs: leak detection on, with
# tools/lsan.supp for GiNaC's CLN tables, kept until exit by design.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tools/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
