// A small POSIX UDP socket (IPv4) for the Cassie packets: bound to an address and port,
// receive with a timeout that reports the sender, send to an endpoint or to the last sender.
//
// Setting up (resolving, binding) throws NetworkError naming the address, the errno text and
// the fix. The per-packet calls never throw: they return a status, so a control loop degrades
// (no packet this tick) rather than stops.
#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace cassie_irl::hw {

// a socket that cannot be set up (bad address, port in use, no permission)
class NetworkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Endpoint {
  sockaddr_in addr{};
  bool valid = false;

  // "a.b.c.d" or a host name, and a port; throws NetworkError when it does not resolve to IPv4
  static Endpoint resolve(const std::string& host, std::uint16_t port);
  std::uint16_t port() const { return ntohs(addr.sin_port); }
  std::string toString() const;  // "127.0.0.1:25001", or "none"
  bool operator==(const Endpoint& o) const {
    return valid == o.valid && addr.sin_addr.s_addr == o.addr.sin_addr.s_addr && addr.sin_port == o.addr.sin_port;
  }
  bool operator!=(const Endpoint& o) const { return !(*this == o); }
};

enum class RecvStatus {
  kOk,       // a datagram arrived (size may differ from what the caller expects: check it)
  kTimeout,  // nothing within the timeout (or nothing waiting, for timeout 0)
  kError,    // a socket error (error() names it); the socket stays usable
};

struct RecvResult {
  RecvStatus status = RecvStatus::kTimeout;
  std::size_t size = 0;  // the datagram's real length, even when it was larger than the buffer
  int error = 0;         // errno of kError
};

enum class SendStatus { kOk, kNoPeer, kWouldBlock, kError };

class UdpSocket {
 public:
  // binds to address:port (port 0: an ephemeral port, see localPort()); the socket is
  // non-blocking. Throws NetworkError naming the address and the reason (e.g. "Address already
  // in use: another cassie_udp_sim or driver holds the port; stop it or choose another --port").
  UdpSocket(const std::string& address, std::uint16_t port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;

  // waits up to timeout_ms (0: do not wait, < 0: wait indefinitely) for one datagram, copies at
  // most capacity bytes into buffer and reports its real length and sender. A datagram records
  // its sender as the last sender.
  RecvResult receive(std::uint8_t* buffer, std::size_t capacity, int timeout_ms, Endpoint* from = nullptr) noexcept;

  SendStatus sendTo(const std::uint8_t* data, std::size_t size, const Endpoint& to) noexcept;
  // to the sender of the last datagram received (kNoPeer before the first one)
  SendStatus sendToLastSender(const std::uint8_t* data, std::size_t size) noexcept;

  const Endpoint& lastSender() const { return last_sender_; }
  Endpoint localEndpoint() const;
  std::uint16_t localPort() const { return localEndpoint().port(); }
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  Endpoint last_sender_;
};

}  // namespace cassie_irl::hw
