#include "hal/host/transport_spec.hpp"

namespace dz::hal::host {

namespace {
bool endpoint(const std::string& text, const char* what, Ipv4Endpoint& out, std::string& error) {
  const auto e = parse_ipv4_endpoint(text);
  if (!e) {
    error = std::string(what) + " '" + text + "' is not a.b.c.d:port";
    return false;
  }
  out = *e;
  return true;
}
}  // namespace

std::optional<TransportSpec> parse_transport_spec(const std::string& text, std::string& error) {
  TransportSpec s;
  if (text == "pty") {
    s.kind = TransportSpec::Kind::Pty;
    return s;
  }
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    error = "transport '" + text +
            "': expected KIND:ARGS (udp, cannelloni, socketcan, "
            "tcp-listen, tcp, tty) or pty";
    return std::nullopt;
  }
  const std::string kind = text.substr(0, colon), arg = text.substr(colon + 1);
  const auto arrow = arg.find('>');
  const std::string left = arg.substr(0, arrow);
  const std::string right = arrow == std::string::npos ? "" : arg.substr(arrow + 1);
  if (kind == "udp" || kind == "cannelloni") {
    s.kind = kind == "udp" ? TransportSpec::Kind::Udp : TransportSpec::Kind::Cannelloni;
    if (!endpoint(left, "local endpoint", s.local, error)) return std::nullopt;
    if (arrow != std::string::npos) {
      Ipv4Endpoint p;
      if (!endpoint(right, "peer endpoint", p, error)) return std::nullopt;
      s.peer = p;
    } else if (s.kind == TransportSpec::Kind::Cannelloni) {
      error = "transport '" + text + "': cannelloni needs LOCAL>PEER";
      return std::nullopt;
    }
    return s;
  }
  if (arrow != std::string::npos) {
    error = "transport '" + text + "': '>' only in udp and cannelloni";
    return std::nullopt;
  }
  if (kind == "tcp-listen" || kind == "tcp") {
    s.kind = kind == "tcp" ? TransportSpec::Kind::Tcp : TransportSpec::Kind::TcpListen;
    Ipv4Endpoint e;
    if (!endpoint(arg, kind == "tcp" ? "peer endpoint" : "local endpoint", e, error))
      return std::nullopt;
    if (s.kind == TransportSpec::Kind::Tcp) {
      s.peer = e;
    } else {
      s.local = e;
    }
    return s;
  }
  if (kind == "socketcan" || kind == "tty") {
    if (arg.empty()) {
      error = "transport '" + text + "': missing " + (kind == "tty" ? "path" : "interface");
      return std::nullopt;
    }
    s.kind = kind == "tty" ? TransportSpec::Kind::Tty : TransportSpec::Kind::SocketCan;
    s.name = arg;
    return s;
  }
  error = "transport '" + text + "': unknown kind '" + kind + "'";
  return std::nullopt;
}

Status HostDatagramLink::open(const TransportSpec& spec, std::string& error) {
  if (spec.kind != TransportSpec::Kind::Udp) {
    error = "not a datagram transport (use udp:LOCAL>PEER)";
    return Status::InvalidArgument;
  }
  const Status s = udp_.open(spec.local, spec.peer);
  if (s != Status::Ok) error = udp_.error();
  return s;
}

Status HostCanLink::open(const TransportSpec& spec, std::string& error) {
  over_.reset();
  if (spec.kind == TransportSpec::Kind::Cannelloni) {
    const Status s = udp_.open(spec.local, spec.peer);
    if (s != Status::Ok) {
      error = udp_.error();
      return s;
    }
    over_ = std::make_unique<CanOverDatagram>(udp_);
    return Status::Ok;
  }
  if (spec.kind == TransportSpec::Kind::SocketCan) {
    const Status s = socketcan_.open(spec.name);
    if (s != Status::Ok) error = socketcan_.error();
    return s;
  }
  error = "not a CAN transport (use cannelloni:LOCAL>PEER or socketcan:IFACE)";
  return Status::InvalidArgument;
}

Status HostStreamLink::open(const TransportSpec& spec, std::string& error, int connect_timeout_ms) {
  listening_ = false;
  switch (spec.kind) {
    case TransportSpec::Kind::TcpListen: {
      const Status s = listener_.open(spec.local);
      if (s != Status::Ok) {
        error = listener_.error();
        return s;
      }
      listening_ = true;
      return Status::Ok;
    }
    case TransportSpec::Kind::Tcp:
      return tcp_connect(*spec.peer, connect_timeout_ms, stream_, error);
    case TransportSpec::Kind::Tty:
      return open_tty(spec.name, stream_, error);
    case TransportSpec::Kind::Pty:
      return open_pty(stream_, slave_path_, error);
    case TransportSpec::Kind::Udp:
    case TransportSpec::Kind::Cannelloni:
    case TransportSpec::Kind::SocketCan:
      break;
  }
  error = "not a byte-stream transport (use tcp-listen:, tcp:, tty: or pty)";
  return Status::InvalidArgument;
}

Status HostStreamLink::poll_accept() {
  if (!listening_ || stream_.is_open()) return stream_.is_open() ? Status::Ok : Status::Closed;
  return listener_.accept(stream_);
}

}  // namespace dz::hal::host
