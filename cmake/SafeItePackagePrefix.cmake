# Read by cpack (CPACK_PROJECT_CONFIG_FILE, cmake/SafeItePackage.cmake) before it installs anything:
# refuses a build configured for another prefix than the package's. The binaries carry their
# configured prefix (the data folder's fallback, src/core/data_dir.cpp) and the install rules
# choose folders by it (the Python module goes to lib/python3/dist-packages only for /usr, the one
# on Debian's sys.path), so a package made from an ordinary /usr/local build would install files
# where nothing looks for them.
if(NOT CPACK_SAFEITE_BUILD_PREFIX STREQUAL CPACK_PACKAGING_INSTALL_PREFIX)
  message(FATAL_ERROR
    "safe-ite: this build was configured for CMAKE_INSTALL_PREFIX=${CPACK_SAFEITE_BUILD_PREFIX}, but the "
    "${CPACK_GENERATOR} package installs into ${CPACK_PACKAGING_INSTALL_PREFIX}: configure with "
    "-DCMAKE_INSTALL_PREFIX=${CPACK_PACKAGING_INSTALL_PREFIX} (or run ./scripts/package, which does)")
endif()
