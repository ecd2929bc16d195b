#pragma once

#include "command.h"

#include <QString>

namespace perigee::cli {

QString topHelp();                             // 'perigee-cli --help': every command of the table
QString commandHelp(const Command& command);   // 'perigee-cli NAME --help'

} // namespace perigee::cli
