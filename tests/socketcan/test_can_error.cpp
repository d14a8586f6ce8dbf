// SPDX-License-Identifier: MIT
// Error frames decode into typed errors; the ENOBUFS policy is bounded.
#include <catch2/catch.hpp>

#include <vector>

#include "swarmbot/hal/socketcan/can_socket.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_can_error {

using namespace swarmbot::socketcan;

TEST_CASE("each error class decodes to its kind", "[can_error]") {
    struct Case {
        std::uint32_t cls;
        CanErrorKind kind;
    };
    const Case cases[] = {
        {CAN_ERR_TX_TIMEOUT, CanErrorKind::tx_timeout}, {CAN_ERR_LOSTARB, CanErrorKind::arbitration_lost},
        {CAN_ERR_PROT, CanErrorKind::protocol_violation}, {CAN_ERR_TRX, CanErrorKind::transceiver},
        {CAN_ERR_ACK, CanErrorKind::no_ack}, {CAN_ERR_BUSOFF, CanErrorKind::bus_off},
        {CAN_ERR_BUSERROR, CanErrorKind::bus_error}, {CAN_ERR_RESTARTED, CanErrorKind::restarted},
        {CAN_ERR_CRTL, CanErrorKind::controller_problem},
    };
    for (const auto& c : cases) {
        const CanError e = decode_error_frame(make_error_frame(c.cls));
        CHECK(e.kind == c.kind);
        CHECK(e.has(c.kind));
        CHECK(e.error_class == c.cls);
    }
}

TEST_CASE("controller states: warning and passive are told apart", "[can_error]") {
    std::array<std::uint8_t, 8> d{};
    d[1] = CAN_ERR_CRTL_TX_WARNING;
    CHECK(decode_error_frame(make_error_frame(CAN_ERR_CRTL, d)).kind == CanErrorKind::error_warning);
    d[1] = CAN_ERR_CRTL_RX_PASSIVE;
    CHECK(decode_error_frame(make_error_frame(CAN_ERR_CRTL, d)).kind == CanErrorKind::error_passive);
    d[1] = CAN_ERR_CRTL_RX_OVERFLOW;
    CHECK(decode_error_frame(make_error_frame(CAN_ERR_CRTL, d)).kind == CanErrorKind::controller_problem);
    d[1] = CAN_ERR_CRTL_TX_PASSIVE | CAN_ERR_CRTL_TX_WARNING;
    const CanError both = decode_error_frame(make_error_frame(CAN_ERR_CRTL, d));
    CHECK(both.kind == CanErrorKind::error_passive);
    CHECK(both.has(CanErrorKind::error_warning));
}

TEST_CASE("a frame with several classes reports the most severe and keeps all", "[can_error]") {
    const CanError e = decode_error_frame(make_error_frame(CAN_ERR_BUSOFF | CAN_ERR_ACK | CAN_ERR_LOSTARB));
    CHECK(e.kind == CanErrorKind::bus_off);
    CHECK(e.has(CanErrorKind::no_ack));
    CHECK(e.has(CanErrorKind::arbitration_lost));
    CHECK_FALSE(e.has(CanErrorKind::restarted));
    // An error frame with no known class still is an error.
    CHECK(decode_error_frame(make_error_frame(0)).kind == CanErrorKind::controller_problem);
}

TEST_CASE("errno values map to kinds", "[can_error]") {
    CHECK(errno_kind(ENETDOWN) == CanErrorKind::interface_down);
    CHECK(errno_kind(ENODEV) == CanErrorKind::interface_down);
    CHECK(errno_kind(ENOBUFS) == CanErrorKind::tx_queue_full);
    CHECK(errno_kind(EIO) == CanErrorKind::io_error);
}

TEST_CASE("ENOBUFS is retried a bounded number of times", "[can_error]") {
    std::vector<int> results;
    std::size_t next = 0;
    int waits = 0;
    auto try_send = [&] { return next < results.size() ? results[next++] : 0; };
    auto wait = [&](int) { ++waits; };

    results = {ENOBUFS, ENOBUFS, 0};
    CHECK(send_with_retry(try_send, wait, 3, 1).ok());
    CHECK(waits == 2);

    results = {ENOBUFS, ENOBUFS, ENOBUFS, ENOBUFS, ENOBUFS, 0};
    next = 0;
    waits = 0;
    const CanError full = send_with_retry(try_send, wait, 3, 1);
    CHECK(full.kind == CanErrorKind::tx_queue_full);
    CHECK(next == 4);  // the first attempt and 3 retries, no more
    CHECK(waits == 3);

    results = {ENETDOWN, 0};
    next = 0;
    waits = 0;
    CHECK(send_with_retry(try_send, wait, 3, 1).kind == CanErrorKind::interface_down);
    CHECK(waits == 0);

    results = {EINTR, 0};
    next = 0;
    CHECK(send_with_retry(try_send, wait, 3, 1).ok());
}

}  // namespace socketcan_test_can_error
