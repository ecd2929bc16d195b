# Icons, presets, the .desktop file and the qrc (see the GUI work).
