#include "cassie_irl/hw/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace cassie_irl::hw {
namespace {

std::string errnoText(int err) { return std::string(std::strerror(err)); }

std::string bindAdvice(int err) {
  switch (err) {
    case EADDRINUSE:
      return "another program (a cassie_udp_sim or driver) holds the port; stop it or choose another port";
    case EADDRNOTAVAIL:
      return "the address is not one of this machine's interfaces; use 127.0.0.1 for loopback, 0.0.0.0 for all "
             "interfaces, or configure the interface (the robot network is 10.10.10.0/24)";
    case EACCES:
      return "ports below 1024 need privileges; use a port above 1024 (Cassie's are 25000 and 25001)";
    default:
      return "check the address and port";
  }
}

}  // namespace

Endpoint Endpoint::resolve(const std::string& host, std::uint16_t port) {
  Endpoint e;
  e.addr.sin_family = AF_INET;
  e.addr.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &e.addr.sin_addr) == 1) {
    e.valid = true;
    return e;
  }
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int err = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (err != 0 || found == nullptr) {
    throw NetworkError("UDP address '" + host + "' does not resolve to an IPv4 address (" + gai_strerror(err) +
                       "); give a dotted address such as 127.0.0.1 or 10.10.10.3");
  }
  e.addr.sin_addr = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  e.valid = true;
  return e;
}

std::string Endpoint::toString() const {
  if (!valid) return "none";
  char text[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &addr.sin_addr, text, sizeof text);
  return std::string(text) + ":" + std::to_string(port());
}

UdpSocket::UdpSocket(const std::string& address, std::uint16_t port) {
  const Endpoint local = Endpoint::resolve(address, port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, IPPROTO_UDP);
  if (fd_ < 0) {
    const int err = errno;
    throw NetworkError("cannot create a UDP socket: " + errnoText(err) + " (check the process' file limits)");
  }
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local.addr), sizeof local.addr) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw NetworkError("cannot bind a UDP socket to " + local.toString() + ": " + errnoText(err) + "; " +
                       bindAdvice(err));
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(other.fd_), last_sender_(other.last_sender_) { other.fd_ = -1; }

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    last_sender_ = other.last_sender_;
    other.fd_ = -1;
  }
  return *this;
}

RecvResult UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity, int timeout_ms, Endpoint* from) noexcept {
  RecvResult result;
  if (timeout_ms != 0) {
    pollfd p{fd_, POLLIN, 0};
    int n;
    do {
      n = ::poll(&p, 1, timeout_ms);
    } while (n < 0 && errno == EINTR);
    if (n == 0) return result;
    if (n < 0) {
      result.status = RecvStatus::kError;
      result.error = errno;
      return result;
    }
  }
  Endpoint sender;
  socklen_t len = sizeof sender.addr;
  // MSG_TRUNC: the return value is the datagram's real length, so a datagram longer than the
  // buffer reads as the wrong length instead of passing as a truncated one
  ssize_t n;
  do {
    n = ::recvfrom(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&sender.addr), &len);
  } while (n < 0 && errno == EINTR);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK) return result;
    result.status = RecvStatus::kError;
    result.error = errno;
    return result;
  }
  sender.valid = true;
  last_sender_ = sender;
  if (from) *from = sender;
  result.status = RecvStatus::kOk;
  result.size = static_cast<std::size_t>(n);
  return result;
}

SendStatus UdpSocket::sendTo(const std::uint8_t* data, std::size_t size, const Endpoint& to) noexcept {
  if (!to.valid) return SendStatus::kNoPeer;
  ssize_t n;
  do {
    n = ::sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&to.addr),
                 sizeof to.addr);
  } while (n < 0 && errno == EINTR);
  if (n < 0) return (errno == EAGAIN || errno == EWOULDBLOCK) ? SendStatus::kWouldBlock : SendStatus::kError;
  return SendStatus::kOk;
}

SendStatus UdpSocket::sendToLastSender(const std::uint8_t* data, std::size_t size) noexcept {
  return sendTo(data, size, last_sender_);
}

Endpoint UdpSocket::localEndpoint() const {
  Endpoint e;
  socklen_t len = sizeof e.addr;
  if (fd_ >= 0 && ::getsockname(fd_, reinterpret_cast<sockaddr*>(&e.addr), &len) == 0) e.valid = true;
  return e;
}

}  // namespace cassie_irl::hw
