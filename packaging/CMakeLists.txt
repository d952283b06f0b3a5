# Debian package through CPack (`cmake --build build --target package`): the binary, a .desktop
# entry, an icon and the demo case, so that an installed `diaphane` opens the demo on its own.
install(FILES diaphane.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES diaphane.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/demo/" DESTINATION ${CMAKE_INSTALL_DATADIR}/diaphane/demo)
install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/diaphane
        RENAME copyright)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME diaphane)
set(CPACK_PACKAGE_VENDOR "Diaphane")
set(CPACK_PACKAGE_CONTACT "Diaphane developers <diaphane@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_INSTALL_DIRECTORY diaphane)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Runtime libraries are found from the binary by dpkg-shlibdeps.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_LICENSE "Apache-2.0")
include(CPack)
