// SPDX-License-Identifier: MIT
#pragma once
// RAII raw PF_CAN socket bound to one interface. Every call returns a CanError value; nothing
// throws and nothing allocates (the interface name lives in a fixed buffer).

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <span>

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include "swarmbot/hal/socketcan/can_error.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"

namespace swarmbot::socketcan {

// A receive filter: a frame passes when (frame_id & mask) == (id & mask). With `invert` it
// passes when that does not hold. Matches standard and extended identifiers alike, and remote
// frames, unless `standard_data_only`.
struct CanFilter {
    std::uint32_t id = 0;
    std::uint32_t mask = 0;
    bool invert = false;
    bool standard_data_only = false;
};
inline constexpr std::size_t max_can_filters = 32;

enum class RxKind : std::uint8_t { frame, error_frame, timeout, failure };

struct RxResult {
    RxKind kind = RxKind::timeout;
    CanError error{};  // the decoded error frame (error_frame) or the failure (failure)
};

constexpr CanErrorKind errno_kind(int err) {
    switch (err) {
        case ENETDOWN:
        case ENODEV:
        case ENXIO: return CanErrorKind::interface_down;
        case ENOBUFS: return CanErrorKind::tx_queue_full;
        default: return CanErrorKind::io_error;
    }
}

// Sends with a bounded retry on ENOBUFS (a full transmit queue): up to `retries` more attempts,
// each after waiting `wait(ms)` for the queue to drain, then tx_queue_full. Other errors are
// reported at once. `try_send()` returns 0 or an errno value. Separate from the socket so that
// the policy is unit-tested without a full queue.
template <class TrySend, class Wait>
CanError send_with_retry(TrySend&& try_send, Wait&& wait, int retries, int wait_ms) {
    for (int attempt = 0;; ++attempt) {
        const int err = try_send();
        if (err == 0) return {};
        if (err == EINTR) continue;
        if (err != ENOBUFS && err != EAGAIN) return CanError::of(errno_kind(err), err);
        if (attempt >= retries) return CanError::of(CanErrorKind::tx_queue_full, err);
        wait(wait_ms);
    }
}

class CanSocket {
public:
    static constexpr int enobufs_retries = 3;  // after the first attempt
    static constexpr int rx_buffer_bytes = 1 << 20;  // receive queue asked for (SO_RCVBUFFORCE), deeper than the kernel default
    static constexpr int enobufs_wait_ms = 2;

    CanSocket() = default;
    CanSocket(const CanSocket&) = delete;
    CanSocket& operator=(const CanSocket&) = delete;
    CanSocket(CanSocket&& o) noexcept : fd_(o.fd_), name_(o.name_), dropped_(o.dropped_) { o.fd_ = -1; }
    CanSocket& operator=(CanSocket&& o) noexcept {
        if (this != &o) {
            close();
            fd_ = o.fd_;
            name_ = o.name_;
            dropped_ = o.dropped_;
            o.fd_ = -1;
        }
        return *this;
    }
    ~CanSocket() { close(); }

    // Opens a raw CAN socket on `ifname`, with error frames enabled (all classes).
    CanError open(const char* ifname) {
        close();
        if (ifname == nullptr || std::strlen(ifname) == 0 || std::strlen(ifname) >= IFNAMSIZ)
            return CanError::of(CanErrorKind::interface_down, ENODEV);
        std::memset(name_.data(), 0, name_.size());
        std::memcpy(name_.data(), ifname, std::strlen(ifname));
        const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
        if (fd < 0) return CanError::of(errno == EAFNOSUPPORT || errno == EPROTONOSUPPORT ? CanErrorKind::interface_down : CanErrorKind::io_error, errno);
        ifreq ifr{};
        std::memcpy(ifr.ifr_name, name_.data(), IFNAMSIZ);
        if (::ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
            const int err = errno;
            ::close(fd);
            return CanError::of(CanErrorKind::interface_down, err);
        }
        sockaddr_can addr{};
        addr.can_family = AF_CAN;
        addr.can_ifindex = ifr.ifr_ifindex;
        if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
            const int err = errno;
            ::close(fd);
            return CanError::of(errno_kind(err), err);
        }
        const can_err_mask_t err_mask = CAN_ERR_MASK;
        const int on = 1;  // every receive then reports how many frames the socket's queue dropped
        if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0 ||
            ::setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on) < 0) {
            const int err = errno;
            ::close(fd);
            return CanError::of(CanErrorKind::io_error, err);
        }
        // A deeper receive queue than the default where the process may have one (CAP_NET_ADMIN):
        // a receiver descheduled for a while drops fewer frames. Without it, the default.
        const int depth = rx_buffer_bytes;
        (void)::setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &depth, sizeof depth);
        fd_ = fd;
        dropped_ = 0;
        return {};
    }

    void close() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
    }

    bool is_open() const { return fd_ >= 0; }
    int fd() const { return fd_; }
    const char* interface_name() const { return name_.data(); }
    // Frames the kernel dropped because this socket's receive queue was full (SO_RXQ_OVFL), as
    // of the latest frame received.
    std::uint32_t rx_dropped() const { return dropped_; }

    // Replaces the receive filters (an empty list receives nothing but error frames).
    CanError set_filters(std::span<const CanFilter> filters) {
        if (fd_ < 0) return CanError::of(CanErrorKind::io_error, EBADF);
        std::array<can_filter, max_can_filters> raw{};
        if (filters.size() > raw.size()) return CanError::of(CanErrorKind::io_error, EINVAL);
        for (std::size_t i = 0; i < filters.size(); ++i) {
            raw[i].can_id = filters[i].id | (filters[i].invert ? CAN_INV_FILTER : 0u);
            raw[i].can_mask = filters[i].mask | (filters[i].standard_data_only ? (CAN_EFF_FLAG | CAN_RTR_FLAG) : 0u);
        }
        if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(), static_cast<socklen_t>(filters.size() * sizeof(can_filter))) < 0)
            return CanError::of(CanErrorKind::io_error, errno);
        return {};
    }

    // Sends one frame (error frames too, for fault injection). ENOBUFS: bounded retry.
    CanError send(const Frame& f) {
        if (fd_ < 0) return CanError::of(CanErrorKind::interface_down, EBADF);
        const can_frame raw = to_raw(f);
        const int fd = fd_;
        return send_under_policy([fd, &raw]() -> int {
            const ssize_t n = ::send(fd, &raw, sizeof raw, MSG_DONTWAIT);
            if (n == static_cast<ssize_t>(sizeof raw)) return 0;
            return n < 0 ? errno : EIO;
        });
    }

    // Sends frames in order with as few system calls as the kernel allows (sendmmsg), each call
    // under send()'s policy (send_with_retry; the count restarts whenever frames got through).
    // Stops at the first error; `sent` (if given) tells how many frames went out.
    CanError send_all(std::span<const Frame> frames, std::size_t* sent = nullptr) {
        if (sent) *sent = 0;
        if (fd_ < 0) return CanError::of(CanErrorKind::interface_down, EBADF);
        constexpr std::size_t batch = 64;
        std::array<can_frame, batch> raw{};
        std::array<iovec, batch> iov{};
        std::array<mmsghdr, batch> msgs{};
        std::size_t done = 0;
        while (done < frames.size()) {
            const std::size_t n = frames.size() - done < batch ? frames.size() - done : batch;
            for (std::size_t i = 0; i < n; ++i) {
                raw[i] = to_raw(frames[done + i]);
                iov[i] = iovec{&raw[i], sizeof(can_frame)};
                msgs[i] = mmsghdr{};
                msgs[i].msg_hdr.msg_iov = &iov[i];
                msgs[i].msg_hdr.msg_iovlen = 1;
            }
            std::size_t k = 0;
            const auto try_send = [&]() -> int {  // 0 once some frames went out
                const int r = ::sendmmsg(fd_, msgs.data() + k, static_cast<unsigned>(n - k), MSG_DONTWAIT);
                if (r <= 0) return r < 0 ? errno : EAGAIN;
                k += static_cast<std::size_t>(r);
                if (sent) *sent = done + k;
                return 0;
            };
            while (k < n)
                if (const CanError e = send_under_policy(try_send); !e.ok()) return e;
            done += n;
        }
        return {};
    }

    // Waits up to `timeout_ms` (0: do not wait) for one frame.
    RxResult receive(Frame& out, int timeout_ms) {
        return receive_impl(out, timeout_ms);
    }

private:
    static can_frame to_raw(const Frame& f) {
        can_frame raw{};
        if (f.error) {
            raw.can_id = (f.id & CAN_ERR_MASK) | CAN_ERR_FLAG;
        } else {
            raw.can_id = f.id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
            if (f.extended) raw.can_id |= CAN_EFF_FLAG;
            if (f.remote) raw.can_id |= CAN_RTR_FLAG;
        }
        raw.len = f.len > max_frame_len ? max_frame_len : f.len;
        std::memcpy(raw.data, f.data.data(), max_frame_len);
        return raw;
    }

    // The one transmit policy: send_with_retry, and a send that fails with an ENETDOWN while the
    // interface is up is repeated once (a socket keeps an ENETDOWN from an earlier down event
    // pending and reports it on its next send even when the interface is up again).
    template <class TrySend>
    CanError send_under_policy(TrySend&& try_send) const {
        const int fd = fd_;
        const auto wait = [fd](int ms) {
            pollfd p{fd, POLLOUT, 0};
            ::poll(&p, 1, ms);
        };
        CanError e = send_with_retry(try_send, wait, enobufs_retries, enobufs_wait_ms);
        if (e.kind == CanErrorKind::interface_down && e.sys_errno == ENETDOWN && interface_up())
            e = send_with_retry(try_send, wait, enobufs_retries, enobufs_wait_ms);
        return e;
    }

    RxResult receive_impl(Frame& out, int timeout_ms) {
        if (fd_ < 0) return {RxKind::failure, CanError::of(CanErrorKind::interface_down, EBADF)};
        can_frame raw{};
        iovec iov{&raw, sizeof raw};
        alignas(cmsghdr) std::array<char, CMSG_SPACE(sizeof(std::uint32_t))> control{};
        msghdr msg{};
        msg.msg_iov = &iov;
        msg.msg_iovlen = 1;
        auto recv_now = [&] {
            ssize_t r;
            do {
                msg.msg_control = control.data();
                msg.msg_controllen = control.size();
                r = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
            } while (r < 0 && errno == EINTR);
            return r;
        };
        // A queued frame is read at once: one system call per frame while a tick's frames
        // arrive, a poll only when the queue is empty.
        ssize_t n = recv_now();
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            if (timeout_ms <= 0) return {RxKind::timeout, CanError::of(CanErrorKind::timeout)};
            pollfd p{fd_, POLLIN, 0};
            // A signal ends the wait early, reported as a timeout: a program that stops on
            // SIGTERM does so promptly instead of after a whole lockstep wait.
            const int r = ::poll(&p, 1, timeout_ms);
            if (r < 0 && errno == EINTR) return {RxKind::timeout, CanError::of(CanErrorKind::timeout)};
            if (r < 0) return {RxKind::failure, CanError::of(CanErrorKind::io_error, errno)};
            if (r == 0) return {RxKind::timeout, CanError::of(CanErrorKind::timeout)};
            n = recv_now();
        }
        if (n < 0) {
            if (errno == EAGAIN || errno == EWOULDBLOCK) return {RxKind::timeout, CanError::of(CanErrorKind::timeout)};
            return {RxKind::failure, CanError::of(errno_kind(errno), errno)};
        }
        if (n != static_cast<ssize_t>(sizeof raw)) return {RxKind::failure, CanError::of(CanErrorKind::io_error, EIO)};
        for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c))
            if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) std::memcpy(&dropped_, CMSG_DATA(c), sizeof dropped_);
        out = Frame{};
        out.error = (raw.can_id & CAN_ERR_FLAG) != 0;
        out.extended = !out.error && (raw.can_id & CAN_EFF_FLAG) != 0;
        out.remote = !out.error && (raw.can_id & CAN_RTR_FLAG) != 0;
        out.id = raw.can_id & (out.error ? CAN_ERR_MASK : (out.extended ? CAN_EFF_MASK : CAN_SFF_MASK));
        out.len = raw.len;
        std::memcpy(out.data.data(), raw.data, max_frame_len);
        if (out.error) return {RxKind::error_frame, decode_error_frame(out)};
        return {RxKind::frame, {}};
    }

public:
    // Whether the interface is administratively up (false when it is gone).
    bool interface_up() const {
        if (fd_ < 0) return false;
        ifreq ifr{};
        std::memcpy(ifr.ifr_name, name_.data(), IFNAMSIZ);
        if (::ioctl(fd_, SIOCGIFFLAGS, &ifr) < 0) return false;
        return (ifr.ifr_flags & IFF_UP) != 0;
    }

private:
    int fd_ = -1;
    std::array<char, IFNAMSIZ> name_{};
    std::uint32_t dropped_ = 0;
};

// Receive filters that pass exactly the protocol's messages (standard data frames), one per
// identifier: everything else on the bus (unused identifiers, extended and remote frames) is
// dropped by the kernel before it costs the receiver anything. Both directions pass, so that the
// host sees another host's frames and the boards another board's.
inline std::array<CanFilter, message_count> protocol_filters() {
    std::array<CanFilter, message_count> f{};
    for (std::size_t i = 0; i < message_count; ++i) f[i] = CanFilter{messages[i].id, CAN_SFF_MASK, false, true};
    return f;
}
static_assert(message_count <= max_can_filters);

}  // namespace swarmbot::socketcan
