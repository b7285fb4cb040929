#include "cassie_irl/ros/loopback_bind.h"

#include <dlfcn.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace cassie_irl {
namespace graph {
namespace {

bool isLoopbackAddress(const std::string& a) { return a == "localhost" || a.rfind("127.", 0) == 0 || a == "::1"; }

// the override roscpp and rospy use: command-line remappings first, then ROS_HOSTNAME, then ROS_IP
std::string addressOverride() {
  std::ifstream cmdline("/proc/self/cmdline", std::ios::binary);
  for (std::string arg; std::getline(cmdline, arg, '\0');) {
    for (const std::string key : {"__hostname:=", "__ip:="}) {
      if (arg.rfind(key, 0) == 0) return arg.substr(key.size());
    }
  }
  for (const char* name : {"ROS_HOSTNAME", "ROS_IP"}) {
    if (const char* v = std::getenv(name); v && *v) return v;
  }
  return {};
}

}  // namespace

bool loopbackOnlyNetwork() {
  static const bool only = isLoopbackAddress(addressOverride());
  return only;
}

}  // namespace graph
}  // namespace cassie_irl

// interposes the C library's bind (see the header): the any-address becomes loopback
extern "C" int bind(int fd, const struct sockaddr* addr, socklen_t len) {
  using BindFn = int (*)(int, const struct sockaddr*, socklen_t);
  static const BindFn next = reinterpret_cast<BindFn>(dlsym(RTLD_NEXT, "bind"));
  if (!next) {
    errno = ENOSYS;
    return -1;
  }
  if (addr && cassie_irl::graph::loopbackOnlyNetwork()) {
    if (addr->sa_family == AF_INET && len >= sizeof(sockaddr_in)) {
      sockaddr_in a{};
      std::memcpy(&a, addr, sizeof(a));
      if (a.sin_addr.s_addr == htonl(INADDR_ANY)) {
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return next(fd, reinterpret_cast<const sockaddr*>(&a), sizeof(a));
      }
    } else if (addr->sa_family == AF_INET6 && len >= sizeof(sockaddr_in6)) {
      sockaddr_in6 a{};
      std::memcpy(&a, addr, sizeof(a));
      if (IN6_IS_ADDR_UNSPECIFIED(&a.sin6_addr)) {
        a.sin6_addr = in6addr_loopback;
        return next(fd, reinterpret_cast<const sockaddr*>(&a), sizeof(a));
      }
    }
  }
  return next(fd, addr, len);
}
