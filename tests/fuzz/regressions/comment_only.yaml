# found by hand before the fuzzer ran: an empty document loaded as NULL and the loader
# dereferenced it (segfault).  A comment-only file is the same empty document.
