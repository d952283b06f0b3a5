# Debian package through CPack: the binary, a .desktop entry, an icon and the demo case.
