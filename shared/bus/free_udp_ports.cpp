#include "bus/free_udp_ports.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ildvs::bus {

std::pair<std::uint16_t, std::uint16_t> free_loopback_udp_ports() {
  int fds[2] = {-1, -1};
  std::uint16_t ports[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    fds[i] = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fds[i] < 0 || ::bind(fds[i], reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(fds[i], reinterpret_cast<sockaddr*>(&a), &len) != 0) {
      const int err = errno;
      for (const int fd : fds)
        if (fd >= 0) ::close(fd);
      throw std::runtime_error(std::string("cannot find a free UDP port on 127.0.0.1: ") +
                               std::strerror(err));
    }
    ports[i] = ntohs(a.sin_port);
  }
  for (const int fd : fds)
    ::close(fd);
  return {ports[0], ports[1]};
}

}  // namespace ildvs::bus
