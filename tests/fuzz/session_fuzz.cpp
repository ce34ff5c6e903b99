// A session file: read, then checked by playing every event on a scratch document, as
// --replay does before it renders.
#include "fuzz_input.h"
#include "phong/core/json_place.h"
#include "phong/core/session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace phong;
    return fuzz::refuseOrAccept([&] {
        Diagnostics diagnostics;
        const JsonContext context{"fuzz.json", fuzz::kNowhere, &diagnostics};
        const Session session = sessionFromJson(parseJsonText(fuzz::bytes(data, size), "fuzz.json"), context);
        checkSession(session, "fuzz.json");
        sessionToJson(session, fuzz::kNowhere).dump(); // what the editor saves must serialise
    });
}
