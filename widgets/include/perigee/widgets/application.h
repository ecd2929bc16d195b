#pragma once

#include <QSize>
#include <QString>

namespace perigee::widgets {

// The whole `perigee` program: parses the command line (QCommandLineParser), then either opens
// the workbench or runs one of the headless commands and exits. app/gui/main.cpp only calls
// this, so the tests can drive everything it does.
//   perigee [SESSION]
//   perigee --screenshot FILE.png [--size WxH] [--open FILE]
//   perigee --export-figures DIR [--open FILE]
int runWorkbench(int argc, char** argv, const char* version);

class MainWindow;

// Headless helpers (they need a QApplication). Each returns an empty string on success.
// Renders `window` at `size` after its background work has finished, to a PNG.
QString renderScreenshot(MainWindow& window, const QString& path, const QSize& size);
// Parses "WxH" (each 200..8000 px); empty on error.
QSize parseSize(const QString& text);

} // namespace perigee::widgets
