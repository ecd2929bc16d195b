// libFuzzer harness: the session-file loader (perigee::io::sessionFromJson) on arbitrary
// bytes. A failed load must say why and leave the settings at their defaults; a successful
// one must hold settings that validate and survive a save/load round trip unchanged.

#include "fuzz_input.h"

#include "perigee/base/error.h"
#include "perigee/io/session.h"

#include <QByteArray>

#include <cstdint>

using namespace perigee;
using perigee::fuzz::fail;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    const io::SessionLoad load = io::sessionFromJson(bytes);
    if (!load.ok) {
        if (load.error.isEmpty())
            fail("session: load failed without a message");
        if (!(load.settings == io::WorkbenchSettings{}))
            fail("session: a failed load changed the settings");
        return 0;
    }
    try {
        io::validate(load.settings);
        load.settings.problem().validate();
    } catch (const perigee::Error& e) {
        fail(std::string("session: loaded settings do not validate: ") + e.what());
    }
    const io::SessionLoad again = io::sessionFromJson(io::sessionToJson(load.settings));
    if (!again.ok)
        fail("session: saved settings do not load again: " + again.error.toStdString());
    if (!(again.settings == load.settings))
        fail("session: save/load round trip changed the settings");
    return 0;
}
