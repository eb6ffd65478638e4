// The one translation unit of libexplore.so (CMakeLists.txt, "The installable package"): every symbol
// comes from the explore_core archive, linked whole; a shared library target needs a source of its own.
