# Consumer tests (filled in by the package work): add_subdirectory, find_package, FetchContent.
