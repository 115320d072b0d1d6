-- Wireshark dissector of the dangerzone safety links (docs/protocol.md, docs/wireshark.md):
--   * robot link (RobotState, SpeedCommand, Diagnostics, ResetRequest) and vision link (HumanFrame), one PDU
--     per UDP datagram;
--   * the same PDUs cut into CAN FD fragments (docs/protocol.md, CAN FD) inside cannelloni v2
--     datagrams (CAN over UDP, default port 20000), reassembled across datagrams.
-- Every field is shown in its wire unit and in SI; the CRC-32C is verified; malformed PDUs and
-- sequence anomalies (repetition, loss, out of order, session change) raise expert info.
-- Load: tshark -X lua_script:sim/wireshark/dangerzone.lua ... (or copy it into the personal
-- plugins folder, Help > About > Folders). Host-side tool (sim/), not part of the firmware.

local bit = bit32 or require("bit")

----------------------------------------------------------------------------------------------
-- CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), table driven
local crc_table = {}
for i = 0, 255 do
  local c = i
  for _ = 1, 8 do
    if bit.band(c, 1) ~= 0 then
      c = bit.bxor(bit.rshift(c, 1), 0x82F63B78)
    else
      c = bit.rshift(c, 1)
    end
  end
  crc_table[i] = c
end

local function crc32c(tvb, offset, len)
  local c = 0xFFFFFFFF
  local bytes = tvb:range(offset, len):bytes()
  for i = 0, len - 1 do
    c = bit.bxor(crc_table[bit.band(bit.bxor(c, bytes:get_index(i)), 0xFF)], bit.rshift(c, 8))
  end
  c = bit.bxor(c, 0xFFFFFFFF)
  if c < 0 then c = c + 4294967296 end
  return c
end

----------------------------------------------------------------------------------------------
-- Wire constants (docs/protocol.md)
local HEADER, CRC = 16, 4
local PROTOCOL_VERSION = 1
local TYPE = { [1] = "RobotState", [2] = "SpeedCommand", [3] = "HumanFrame", [4] = "Diagnostics",
               [5] = "ResetRequest" }
local PAYLOAD = { [1] = 64, [2] = 12, [4] = 300, [5] = 12 }  -- HumanFrame: 8 .. max
local HUMAN_FIXED, SHAPE_BYTES, POINT_BYTES = 8, 8, 12
local DELTA_ONE = 65535
local JOINTS = 7
local MAX_ANGLE_URAD, MAX_SPEED_URAD_S = 64000000, 100000000
local MAX_COORD_UM, MAX_RADIUS_UM, MAX_LATENCY_US = 8000000, 2000000, 1000000
local CONTROLLER_STATUS = { [1] = "Running", [2] = "Holding", [3] = "Stopping", [4] = "Stopped",
                            [5] = "Fault" }
local SAFETY_STATE = { [1] = "Startup", [2] = "Run", [3] = "Degraded", [4] = "SafeStop",
                       [5] = "Fault" }
local SENSOR_STATUS = { [0] = "ok", [1] = "degraded", [2] = "blind" }
local SHAPE_KIND = { [1] = "sphere", [2] = "capsule", [3] = "polytope" }
local STOP_REQUEST = { [0] = "none", [1] = "stop" }
local STOP_CATEGORY = { [0] = "stop 0 (remove power)", [1] = "stop 1 (controlled, then power off)",
                        [2] = "stop 2 (controlled, power kept)" }
local DIAG_CODE = { [0x0000] = "none", [0x0101] = "robot link timeout",
                    [0x0102] = "vision link timeout", [0x0103] = "robot link errors",
                    [0x0104] = "vision link errors", [0x0105] = "echo stale",
                    [0x0201] = "vision blind", [0x0202] = "vision degraded",
                    [0x0301] = "input out of range", [0x0302] = "core refused",
                    [0x0401] = "internal mismatch", [0x0402] = "cycle overrun" }
local REJECT = { [0] = "accepted", "too_short", "too_long", "all_zero", "crc_zero", "crc_mismatch",
                 "bad_version", "unknown_type", "length_mismatch", "field_range", "inconsistent",
                 "bad_shape", "capacity", "wrong_connection", "wrong_type", "session_change",
                 "repeated", "out_of_order", "sequence_jump", "timestamp_backwards", "delay",
                 "cobs_empty", "cobs_zero_byte", "cobs_truncated", "cobs_overflow",
                 "fragment_bad", "fragment_mixed", "fragment_duplicate", "fragment_stale" }
-- CAN FD fragmentation: 64-byte frames, data[0] = index << 4 | (count - 1), data[1] = tag.
local CAN_FRAME, CAN_FRAG_DATA = 64, 62
local CAN_TYPE_OF_OFFSET = { [0] = 2, [1] = 1, [2] = 4, [4] = 5 }  -- (id - base) >> 4 -> PDU type
local CAN_FRAGMENTS = { [1] = 2, [2] = 1, [4] = 6, [5] = 1 }

----------------------------------------------------------------------------------------------
local dz = Proto("dangerzone", "dangerzone safety link")
local F = {}
local function add(name, f) F[name] = f end
add("type", ProtoField.uint8("dangerzone.type", "PDU type", base.DEC, TYPE))
add("version", ProtoField.uint8("dangerzone.version", "Protocol version", base.DEC))
add("conn", ProtoField.uint16("dangerzone.connection_id", "Connection ID", base.HEX))
add("seq", ProtoField.uint32("dangerzone.sequence", "Sequence number", base.DEC))
add("ts", ProtoField.uint32("dangerzone.timestamp_us", "Sender timestamp (us)", base.DEC))
add("session", ProtoField.uint16("dangerzone.session_id", "Session ID", base.HEX))
add("plen", ProtoField.uint16("dangerzone.payload_length", "Payload length (bytes)", base.DEC))
add("crc", ProtoField.uint32("dangerzone.crc", "CRC-32C", base.HEX))
add("crc_calc", ProtoField.uint32("dangerzone.crc.computed", "CRC-32C computed", base.HEX))
add("crc_status", ProtoField.string("dangerzone.crc.status", "CRC status"))
add("seq_status", ProtoField.string("dangerzone.seq.status", "Sequence analysis"))
add("seq_expected", ProtoField.uint32("dangerzone.seq.expected", "Expected sequence", base.DEC))
add("reject", ProtoField.string("dangerzone.reject", "Receiver verdict (reject reason)"))
-- RobotState
add("rs_n", ProtoField.uint8("dangerzone.rs.joint_count", "Joint count", base.DEC))
add("rs_status", ProtoField.uint8("dangerzone.rs.status", "Controller status", base.DEC,
                                  CONTROLLER_STATUS))
add("rs_delta", ProtoField.uint16("dangerzone.rs.applied_delta", "Applied delta (1/65535)",
                                  base.DEC))
add("rs_delta_v", ProtoField.double("dangerzone.rs.applied_delta_value", "Applied delta"))
add("rs_echo", ProtoField.uint32("dangerzone.rs.echo_command_sequence",
                                 "Echo of SpeedCommand sequence", base.DEC))
add("rs_q", ProtoField.int32("dangerzone.rs.q_urad", "q (urad)", base.DEC))
add("rs_q_rad", ProtoField.double("dangerzone.rs.q_rad", "q (rad)"))
add("rs_qd", ProtoField.int32("dangerzone.rs.qd_n_urad_s", "qd_n (urad/s)", base.DEC))
add("rs_qd_rad", ProtoField.double("dangerzone.rs.qd_n_rad_s", "qd_n (rad/s)"))
-- SpeedCommand
add("sc_delta", ProtoField.uint16("dangerzone.sc.delta", "delta (1/65535)", base.DEC))
add("sc_delta_v", ProtoField.double("dangerzone.sc.delta_value", "delta"))
add("sc_stop", ProtoField.uint8("dangerzone.sc.stop_request", "Stop request", base.DEC,
                                STOP_REQUEST))
add("sc_cat", ProtoField.uint8("dangerzone.sc.stop_category", "Stop category (IEC 60204-1)",
                               base.DEC, STOP_CATEGORY))
add("sc_state", ProtoField.uint8("dangerzone.sc.safety_state", "Safety state", base.DEC,
                                 SAFETY_STATE))
add("sc_res", ProtoField.uint8("dangerzone.sc.reserved", "Reserved", base.HEX))
add("sc_diag", ProtoField.uint16("dangerzone.sc.diagnostic_code", "Diagnostic code", base.HEX,
                                 DIAG_CODE))
add("sc_echo", ProtoField.uint32("dangerzone.sc.echo_robot_sequence",
                                 "Echo of RobotState sequence", base.DEC))
-- HumanFrame
add("hf_lat", ProtoField.uint32("dangerzone.hf.latency_us", "Capture-to-send latency (us)",
                                base.DEC))
add("hf_status", ProtoField.uint8("dangerzone.hf.sensor_status", "Sensor status", base.DEC,
                                  SENSOR_STATUS))
add("hf_res", ProtoField.uint8("dangerzone.hf.reserved", "Reserved", base.HEX))
add("hf_count", ProtoField.uint16("dangerzone.hf.shape_count", "Shape count", base.DEC))
add("sh_kind", ProtoField.uint8("dangerzone.hf.shape.kind", "Kind", base.DEC, SHAPE_KIND))
add("sh_person", ProtoField.uint8("dangerzone.hf.shape.person_id", "Person ID", base.DEC))
add("sh_part", ProtoField.uint8("dangerzone.hf.shape.body_part_id", "Body part ID", base.DEC))
add("sh_np", ProtoField.uint8("dangerzone.hf.shape.point_count", "Point count", base.DEC))
add("sh_r", ProtoField.uint32("dangerzone.hf.shape.radius_um", "Radius (um)", base.DEC))
add("pt_x", ProtoField.int32("dangerzone.hf.point.x_um", "x (um)", base.DEC))
add("pt_y", ProtoField.int32("dangerzone.hf.point.y_um", "y (um)", base.DEC))
add("pt_z", ProtoField.int32("dangerzone.hf.point.z_um", "z (um)", base.DEC))
-- Diagnostics
add("dg_state", ProtoField.uint8("dangerzone.dg.safety_state", "Safety state", base.DEC,
                                 SAFETY_STATE))
add("dg_res", ProtoField.uint8("dangerzone.dg.reserved", "Reserved", base.HEX))
add("dg_code", ProtoField.uint16("dangerzone.dg.last_diagnostic_code", "Last diagnostic code",
                                 base.HEX, DIAG_CODE))
add("dg_cycles", ProtoField.uint32("dangerzone.dg.cycles", "Cycles", base.DEC))
add("dg_changes", ProtoField.uint32("dangerzone.dg.state_changes", "State changes", base.DEC))
add("dg_trips", ProtoField.uint32("dangerzone.dg.monitor_trips", "Monitor trips", base.DEC))
add("dg_worst", ProtoField.uint32("dangerzone.dg.cycle_time_worst_ns", "Worst cycle time (ns)",
                                  base.DEC))
add("dg_typ", ProtoField.uint32("dangerzone.dg.cycle_time_typical_ns",
                                "Typical cycle time (ns)", base.DEC))
add("dg_lost", ProtoField.uint32("dangerzone.dg.link.lost", "Lost PDUs", base.DEC))
add("dg_wd", ProtoField.uint32("dangerzone.dg.link.watchdog_expiries", "Watchdog expiries",
                               base.DEC))
add("dg_ctr", ProtoField.uint32("dangerzone.dg.link.counter", "Counter", base.DEC))
add("dg_nonce", ProtoField.uint32("dangerzone.dg.reset_nonce", "Reset nonce (FAULT only)", base.HEX))
-- ResetRequest (docs/protocol.md 6.2)
add("rr_nonce", ProtoField.uint32("dangerzone.rr.nonce", "Nonce answered", base.HEX))
add("rr_token", ProtoField.uint32("dangerzone.rr.token", "Token (CRC-32C DZRESET1|config CRC|nonce)",
                                  base.HEX))
add("rr_req", ProtoField.uint16("dangerzone.rr.requester_id", "Requester ID", base.DEC))
add("rr_res", ProtoField.uint16("dangerzone.rr.reserved", "Reserved", base.HEX))
-- CAN FD fragment (inside cannelloni)
add("fr_index", ProtoField.uint8("dangerzone.can.fragment_index", "Fragment index", base.DEC))
add("fr_count", ProtoField.uint8("dangerzone.can.fragment_count", "Fragment count", base.DEC))
add("fr_tag", ProtoField.uint8("dangerzone.can.cycle_tag", "Cycle tag (sequence & 0xFF)",
                               base.HEX))
add("fr_data", ProtoField.bytes("dangerzone.can.fragment_data", "Fragment data"))
add("fr_done", ProtoField.framenum("dangerzone.can.reassembled_in", "Reassembled in frame"))
local fields = {}
for _, f in pairs(F) do fields[#fields + 1] = f end
dz.fields = fields

local E = {
  crc = ProtoExpert.new("dangerzone.expert.crc_mismatch", "CRC-32C mismatch (corruption)",
                        expert.group.CHECKSUM, expert.severity.ERROR),
  crc_zero = ProtoExpert.new("dangerzone.expert.crc_zero", "CRC field is zero (never sent)",
                             expert.group.CHECKSUM, expert.severity.ERROR),
  all_zero = ProtoExpert.new("dangerzone.expert.all_zero", "All-zero PDU",
                             expert.group.MALFORMED, expert.severity.ERROR),
  malformed = ProtoExpert.new("dangerzone.expert.malformed", "Malformed PDU",
                              expert.group.MALFORMED, expert.severity.ERROR),
  range = ProtoExpert.new("dangerzone.expert.field_range", "Field out of range / inconsistent",
                          expert.group.PROTOCOL, expert.severity.ERROR),
  repeat_ = ProtoExpert.new("dangerzone.expert.seq_repeated", "Sequence repeated",
                            expert.group.SEQUENCE, expert.severity.WARN),
  gap = ProtoExpert.new("dangerzone.expert.seq_gap", "Sequence gap (PDUs lost)",
                        expert.group.SEQUENCE, expert.severity.WARN),
  old = ProtoExpert.new("dangerzone.expert.seq_out_of_order", "Sequence out of order",
                        expert.group.SEQUENCE, expert.severity.WARN),
  session = ProtoExpert.new("dangerzone.expert.session_change", "Session changed (peer restart)",
                            expert.group.SEQUENCE, expert.severity.NOTE),
  fragment = ProtoExpert.new("dangerzone.expert.fragment_bad", "Bad CAN FD fragment",
                             expert.group.MALFORMED, expert.severity.ERROR),
  stop = ProtoExpert.new("dangerzone.expert.stop", "Stop requested",
                         expert.group.RESPONSE_CODE, expert.severity.NOTE),
}
dz.experts = { E.crc, E.crc_zero, E.all_zero, E.malformed, E.range, E.repeat_, E.gap, E.old,
               E.session, E.fragment, E.stop }

dz.prefs.udp_ports = Pref.range("UDP ports", "30101-30104",
                                "UDP ports carrying one dangerzone PDU per datagram (docs/protocol.md 7.2 defaults)", 65535)
dz.prefs.can_base = Pref.uint("CAN base ID", 0x100, "CAN ID of SpeedCommand fragment 0")

----------------------------------------------------------------------------------------------
-- Sequence analysis: per transport (UDP, CAN) and connection ID, computed on the first pass and
-- remembered per frame, so that re-dissection shows the same verdict.
local seq_state, seq_result = {}, {}

local function analyse_sequence(pinfo, key, transport, conn, session, seq)
  local rk = pinfo.number .. ":" .. key
  conn = transport .. ":" .. conn
  if not pinfo.visited and seq_result[rk] == nil then
    local s = seq_state[conn]
    local r
    if s == nil then
      r = { "first" }
      seq_state[conn] = { session = session, seq = seq }
    elseif s.session ~= session then
      r = { "session_change" }
      seq_state[conn] = { session = session, seq = seq }
    else
      local d = (seq - s.seq) % 4294967296
      if d == 1 then
        r = { "ok" }
      elseif d == 0 then
        r = { "repeated", s.seq + 1 }
      elseif d < 2147483648 then
        r = { "gap", (s.seq + 1) % 4294967296, d - 1 }
      else
        r = { "out_of_order", (s.seq + 1) % 4294967296 }
      end
      if d ~= 0 and d < 2147483648 then s.seq = seq end
    end
    seq_result[rk] = r
  end
  return seq_result[rk] or { "unknown" }
end

----------------------------------------------------------------------------------------------
local function joint_units(tree, tvb, o, f_raw, f_si, i)
  local raw = tvb:range(o, 4):le_int()
  local item = tree:add_le(f_raw, tvb:range(o, 4))
  item:prepend_text("[" .. i .. "] ")
  tree:add(f_si, tvb:range(o, 4), raw / 1e6):prepend_text("[" .. i .. "] ")
  return raw
end

local function dissect_robot_state(tvb, pinfo, tree, o)
  local problems = {}
  local n = tvb:range(o, 1):uint()
  tree:add(F.rs_n, tvb:range(o, 1))
  if n < 1 or n > JOINTS then problems[#problems + 1] = "joint_count " .. n end
  local st = tvb:range(o + 1, 1):uint()
  tree:add(F.rs_status, tvb:range(o + 1, 1))
  if CONTROLLER_STATUS[st] == nil then problems[#problems + 1] = "controller status " .. st end
  local d = tvb:range(o + 2, 2):le_uint()
  tree:add_le(F.rs_delta, tvb:range(o + 2, 2))
  tree:add(F.rs_delta_v, tvb:range(o + 2, 2), d / DELTA_ONE)
  tree:add_le(F.rs_echo, tvb:range(o + 4, 4))
  local qt = tree:add(dz, tvb:range(o + 8, 28), "Joint positions q")
  local vt = tree:add(dz, tvb:range(o + 36, 28), "Nominal velocities qd_n (at delta = 1)")
  for i = 0, JOINTS - 1 do
    local q = joint_units(qt, tvb, o + 8 + 4 * i, F.rs_q, F.rs_q_rad, i)
    local v = joint_units(vt, tvb, o + 36 + 4 * i, F.rs_qd, F.rs_qd_rad, i)
    if i >= n and (q ~= 0 or v ~= 0) then
      problems[#problems + 1] = "unused joint slot " .. i .. " not zero"
    elseif i < n and (math.abs(q) > MAX_ANGLE_URAD or math.abs(v) > MAX_SPEED_URAD_S) then
      problems[#problems + 1] = "joint " .. i .. " out of range"
    end
  end
  return problems, string.format("n=%d delta_applied=%.4f", n, d / DELTA_ONE)
end

local function dissect_speed_command(tvb, pinfo, tree, o)
  local problems = {}
  local d = tvb:range(o, 2):le_uint()
  tree:add_le(F.sc_delta, tvb:range(o, 2))
  tree:add(F.sc_delta_v, tvb:range(o, 2), d / DELTA_ONE)
  local stop = tvb:range(o + 2, 1):uint()
  local stop_item = tree:add(F.sc_stop, tvb:range(o + 2, 1))
  local cat = tvb:range(o + 3, 1):uint()
  tree:add(F.sc_cat, tvb:range(o + 3, 1))
  local st = tvb:range(o + 4, 1):uint()
  tree:add(F.sc_state, tvb:range(o + 4, 1))
  local res = tvb:range(o + 5, 1):uint()
  tree:add(F.sc_res, tvb:range(o + 5, 1))
  tree:add_le(F.sc_diag, tvb:range(o + 6, 2))
  tree:add_le(F.sc_echo, tvb:range(o + 8, 4))
  if stop > 1 then problems[#problems + 1] = "stop_request " .. stop end
  if cat > 2 then problems[#problems + 1] = "stop_category " .. cat end
  if SAFETY_STATE[st] == nil then problems[#problems + 1] = "safety_state " .. st end
  if res ~= 0 then problems[#problems + 1] = "reserved not zero" end
  if stop == 1 and d ~= 0 then problems[#problems + 1] = "stop with delta > 0" end
  if stop == 0 and cat ~= 0 then problems[#problems + 1] = "stop category without stop" end
  if stop == 1 then
    stop_item:add_proto_expert_info(E.stop, "Stop requested, category " .. cat)
  end
  return problems, string.format("delta=%.4f%s", d / DELTA_ONE, stop == 1 and " STOP" or "")
end

local function dissect_human_frame(tvb, pinfo, tree, o, len)
  local problems = {}
  local lat = tvb:range(o, 4):le_uint()
  tree:add_le(F.hf_lat, tvb:range(o, 4))
  if lat > MAX_LATENCY_US then problems[#problems + 1] = "latency " .. lat end
  local st = tvb:range(o + 4, 1):uint()
  tree:add(F.hf_status, tvb:range(o + 4, 1))
  if SENSOR_STATUS[st] == nil then problems[#problems + 1] = "sensor_status " .. st end
  if tvb:range(o + 5, 1):uint() ~= 0 then problems[#problems + 1] = "reserved not zero" end
  tree:add(F.hf_res, tvb:range(o + 5, 1))
  local count = tvb:range(o + 6, 2):le_uint()
  tree:add_le(F.hf_count, tvb:range(o + 6, 2))
  local p, stop = o + HUMAN_FIXED, o + len
  for s = 0, count - 1 do
    if p + SHAPE_BYTES > stop then
      problems[#problems + 1] = "shape " .. s .. " truncated"
      break
    end
    local kind = tvb:range(p, 1):uint()
    local np = tvb:range(p + 3, 1):uint()
    local size = SHAPE_BYTES + POINT_BYTES * np
    if p + size > stop then
      problems[#problems + 1] = "shape " .. s .. " points truncated"
      break
    end
    local st_ = tree:add(dz, tvb:range(p, size),
                         string.format("Shape %d: %s", s, SHAPE_KIND[kind] or "unknown"))
    st_:add(F.sh_kind, tvb:range(p, 1))
    st_:add(F.sh_person, tvb:range(p + 1, 1))
    st_:add(F.sh_part, tvb:range(p + 2, 1))
    st_:add(F.sh_np, tvb:range(p + 3, 1))
    local r = tvb:range(p + 4, 4):le_uint()
    st_:add_le(F.sh_r, tvb:range(p + 4, 4)):append_text(string.format(" = %.6f m", r / 1e6))
    if SHAPE_KIND[kind] == nil or (kind == 1 and np ~= 1) or (kind == 2 and np ~= 2) or
       (kind == 3 and (np < 1 or np > 128)) then
      problems[#problems + 1] = "shape " .. s .. " kind/point count"
    end
    if r > MAX_RADIUS_UM then problems[#problems + 1] = "shape " .. s .. " radius" end
    for k = 0, np - 1 do
      local q = p + SHAPE_BYTES + POINT_BYTES * k
      local x, y, z = tvb:range(q, 4):le_int(), tvb:range(q + 4, 4):le_int(),
                      tvb:range(q + 8, 4):le_int()
      local pt = st_:add(dz, tvb:range(q, 12),
                         string.format("Point %d: (%.6f, %.6f, %.6f) m", k, x / 1e6, y / 1e6,
                                       z / 1e6))
      pt:add_le(F.pt_x, tvb:range(q, 4))
      pt:add_le(F.pt_y, tvb:range(q + 4, 4))
      pt:add_le(F.pt_z, tvb:range(q + 8, 4))
      if math.abs(x) > MAX_COORD_UM or math.abs(y) > MAX_COORD_UM or
         math.abs(z) > MAX_COORD_UM then
        problems[#problems + 1] = "shape " .. s .. " point " .. k .. " out of range"
      end
    end
    p = p + size
  end
  if #problems == 0 and p ~= stop then problems[#problems + 1] = "trailing payload bytes" end
  return problems, string.format("%s shapes=%d latency=%d us", SENSOR_STATUS[st] or "?", count,
                                 lat)
end

local function dissect_diagnostics(tvb, pinfo, tree, o)
  local problems = {}
  local st = tvb:range(o, 1):uint()
  tree:add(F.dg_state, tvb:range(o, 1))
  if SAFETY_STATE[st] == nil then problems[#problems + 1] = "safety_state " .. st end
  tree:add(F.dg_res, tvb:range(o + 1, 1))
  if tvb:range(o + 1, 1):uint() ~= 0 then problems[#problems + 1] = "reserved not zero" end
  tree:add_le(F.dg_code, tvb:range(o + 2, 2))
  tree:add_le(F.dg_cycles, tvb:range(o + 4, 4))
  tree:add_le(F.dg_changes, tvb:range(o + 8, 4))
  tree:add_le(F.dg_trips, tvb:range(o + 12, 4))
  tree:add_le(F.dg_worst, tvb:range(o + 16, 4))
  tree:add_le(F.dg_typ, tvb:range(o + 20, 4))
  local names = { [0] = "robot link receiver", [1] = "vision link receiver" }
  for l = 0, 1 do
    local b = o + 24 + l * 136
    local lt = tree:add(dz, tvb:range(b, 136), "Link " .. l .. ": " .. names[l])
    lt:add_le(F.dg_lost, tvb:range(b, 4))
    lt:add_le(F.dg_wd, tvb:range(b + 4, 4))
    for r = 0, 31 do
      lt:add_le(F.dg_ctr, tvb:range(b + 8 + 4 * r, 4)):prepend_text(
          (REJECT[r] or ("slot " .. r)) .. ": ")
    end
  end
  tree:add_le(F.dg_nonce, tvb:range(o + 296, 4))
  local nonce = tvb:range(o + 296, 4):le_uint()
  if nonce ~= 0 and st ~= 5 then problems[#problems + 1] = "reset nonce outside FAULT" end
  return problems, "state=" .. (SAFETY_STATE[st] or "?") ..
                   (nonce ~= 0 and string.format(" nonce=0x%08x", nonce) or "")
end

local function dissect_reset_request(tvb, pinfo, tree, o)
  local problems = {}
  local nonce = tvb:range(o, 4):le_uint()
  tree:add_le(F.rr_nonce, tvb:range(o, 4))
  if nonce == 0 then problems[#problems + 1] = "nonce 0" end
  tree:add_le(F.rr_token, tvb:range(o + 4, 4))
  local req = tvb:range(o + 8, 2):le_uint()
  tree:add_le(F.rr_req, tvb:range(o + 8, 2))
  if req == 0 then problems[#problems + 1] = "requester_id 0" end
  tree:add_le(F.rr_res, tvb:range(o + 10, 2))
  if tvb:range(o + 10, 2):le_uint() ~= 0 then problems[#problems + 1] = "reserved not zero" end
  return problems, string.format("requester=%d nonce=0x%08x", req, nonce)
end

local PAYLOAD_DISSECTOR = { [1] = dissect_robot_state, [2] = dissect_speed_command,
                            [3] = dissect_human_frame, [4] = dissect_diagnostics,
                            [5] = dissect_reset_request }

-- One PDU in tvb[0, len). `key` tells PDUs of one packet apart. Returns the verdict string.
local function dissect_pdu(tvb, pinfo, root, key, how, transport)
  local len = tvb:len()
  local tree = root:add(dz, tvb:range(0, len), "dangerzone PDU" .. (how or ""))
  local function reject(reason, expert_field, text, item)
    tree:add(F.reject, reason):set_generated()
    ;(item or tree):add_proto_expert_info(expert_field, text)
    pinfo.cols.info:append(" [" .. reason .. "]")
    return reason
  end
  pinfo.cols.protocol = "DZ"
  if len < HEADER + CRC then
    return reject("too_short", E.malformed, "PDU of " .. len .. " bytes, shorter than 20")
  end
  local all_zero = true
  local bytes = tvb:range(0, len):bytes()
  for i = 0, len - 1 do
    if bytes:get_index(i) ~= 0 then all_zero = false break end
  end
  local t = tvb:range(0, 1):uint()
  tree:add(F.type, tvb:range(0, 1))
  tree:add(F.version, tvb:range(1, 1))
  tree:add_le(F.conn, tvb:range(2, 2))
  local seq = tvb:range(4, 4):le_uint()
  tree:add_le(F.seq, tvb:range(4, 4))
  tree:add_le(F.ts, tvb:range(8, 4))
  tree:add_le(F.session, tvb:range(12, 2))
  local plen = tvb:range(14, 2):le_uint()
  tree:add_le(F.plen, tvb:range(14, 2))
  local crc = tvb:range(len - CRC, 4):le_uint()
  local crc_item = tree:add_le(F.crc, tvb:range(len - CRC, 4))
  pinfo.cols.info:append((TYPE[t] or ("type " .. t)) .. " seq=" .. seq .. " ")
  if all_zero then return reject("all_zero", E.all_zero, "Every byte of the PDU is 0x00") end
  local calc = crc32c(tvb, 0, len - CRC)
  if calc == 0 then calc = 1 end
  tree:add(F.crc_calc, tvb:range(len - CRC, 4), calc):set_generated()
  if crc == 0 then
    tree:add(F.crc_status, "bad"):set_generated()
    return reject("crc_zero", E.crc_zero, "CRC field 0", crc_item)
  end
  if crc ~= calc then
    tree:add(F.crc_status, "bad"):set_generated()
    return reject("crc_mismatch", E.crc, string.format("CRC-32C 0x%08x, computed 0x%08x", crc,
                                                       calc), crc_item)
  end
  tree:add(F.crc_status, "good"):set_generated()
  if tvb:range(1, 1):uint() ~= PROTOCOL_VERSION then
    return reject("bad_version", E.malformed, "Protocol version " .. tvb:range(1, 1):uint())
  end
  if TYPE[t] == nil then return reject("unknown_type", E.malformed, "PDU type " .. t) end
  local body = len - HEADER - CRC
  local fixed = PAYLOAD[t]
  if plen ~= body or (fixed ~= nil and body ~= fixed) or (t == 3 and body < HUMAN_FIXED) then
    return reject("length_mismatch", E.malformed,
                  "payload_length " .. plen .. ", bytes present " .. body)
  end
  local conn = tvb:range(2, 2):le_uint()
  local session = tvb:range(12, 2):le_uint()
  if conn == 0 or session == 0 then
    return reject("field_range", E.range, "connection ID or session ID is 0")
  end
  local pt = tree:add(dz, tvb:range(HEADER, body), TYPE[t] .. " payload")
  local problems, summary = PAYLOAD_DISSECTOR[t](tvb, pinfo, pt, HEADER, body)
  pinfo.cols.info:append(summary)
  if #problems > 0 then
    return reject("field_range", E.range, table.concat(problems, "; "), pt)
  end
  -- Sequence analysis, as the receiver does it: only for PDUs that passed every check above.
  local r = analyse_sequence(pinfo, key, transport, conn, session, seq)
  local si = tree:add(F.seq_status, r[1]):set_generated()
  if r[2] ~= nil then tree:add(F.seq_expected, r[2]):set_generated() end
  if r[1] == "repeated" then
    si:add_proto_expert_info(E.repeat_, "Sequence " .. seq .. " repeated")
    pinfo.cols.info:append(" [repeated]")
  elseif r[1] == "gap" then
    si:add_proto_expert_info(E.gap, string.format("Sequence gap: %d PDU(s) lost before %d",
                                                  r[3], seq))
    pinfo.cols.info:append(" [gap]")
  elseif r[1] == "out_of_order" then
    si:add_proto_expert_info(E.old, "Sequence " .. seq .. " older than expected " .. r[2])
    pinfo.cols.info:append(" [out of order]")
  elseif r[1] == "session_change" then
    si:add_proto_expert_info(E.session, string.format("Session 0x%04x", session))
  end
  -- Receiver verdict: a repeated or older sequence is rejected; a gap is accepted (loss counted).
  local verdict = "accepted"
  if r[1] == "repeated" or r[1] == "out_of_order" then verdict = r[1] end
  tree:add(F.reject, verdict):set_generated()
  return verdict
end

function dz.dissector(tvb, pinfo, tree)
  pinfo.cols.info:clear()
  dissect_pdu(tvb, pinfo, tree, "udp", nil, "udp")
  return tvb:len()
end

-- Heuristic for UDP ports outside the preference: version 1, a known type, consistent length.
local function dz_heuristic(tvb, pinfo, tree)
  local len = tvb:len()
  if len < HEADER + CRC then return false end
  local t, v = tvb:range(0, 1):uint(), tvb:range(1, 1):uint()
  if v ~= PROTOCOL_VERSION or TYPE[t] == nil then return false end
  if tvb:range(14, 2):le_uint() ~= len - HEADER - CRC then return false end
  dz.dissector(tvb, pinfo, tree)
  return true
end

----------------------------------------------------------------------------------------------
-- cannelloni v2 (CAN over UDP): header version u8 | op_code u8 | seq_no u8 | count u16 (BE),
-- frames can_id u32 BE (EFF 0x80000000, RTR 0x40000000, ERR 0x20000000) | len u8 (0x80: FD,
-- then a flags byte) | data.
local cn = Proto("dzcannelloni", "cannelloni v2 (CAN over UDP), dangerzone view")
local C = {
  version = ProtoField.uint8("dzcannelloni.version", "Version", base.DEC),
  op = ProtoField.uint8("dzcannelloni.op_code", "Op code", base.DEC,
                        { [0] = "DATA", [1] = "ACK", [2] = "NACK" }),
  seq = ProtoField.uint8("dzcannelloni.seq_no", "Sequence number", base.DEC),
  count = ProtoField.uint16("dzcannelloni.count", "Frame count", base.DEC),
  id = ProtoField.uint32("dzcannelloni.can_id", "CAN ID", base.HEX, nil, 0x1FFFFFFF),
  eff = ProtoField.bool("dzcannelloni.eff", "Extended (EFF)", 32, nil, 0x80000000),
  rtr = ProtoField.bool("dzcannelloni.rtr", "Remote (RTR)", 32, nil, 0x40000000),
  err = ProtoField.bool("dzcannelloni.err", "Error frame (ERR)", 32, nil, 0x20000000),
  fd = ProtoField.bool("dzcannelloni.fd", "CAN FD", 8, nil, 0x80),
  len = ProtoField.uint8("dzcannelloni.len", "Length (bytes)", base.DEC, nil, 0x7F),
  flags = ProtoField.uint8("dzcannelloni.fd_flags", "FD flags (BRS 0x01, ESI 0x02, FDF 0x04)",
                           base.HEX),
  data = ProtoField.bytes("dzcannelloni.data", "Data"),
}
cn.fields = { C.version, C.op, C.seq, C.count, C.id, C.eff, C.rtr, C.err, C.fd, C.len, C.flags,
              C.data }
local CE = ProtoExpert.new("dzcannelloni.expert.malformed", "Malformed cannelloni datagram",
                           expert.group.MALFORMED, expert.severity.ERROR)
cn.experts = { CE }
cn.prefs.port = Pref.uint("UDP port", 20000, "cannelloni UDP port")

-- Reassembly of CAN FD fragments across datagrams, keyed by PDU type and cycle tag; computed
-- on the first pass, looked up afterwards.
local partial, done = {}, {}

local function dissect_fragment(tvb, pinfo, tree, range, frame_key)
  local base_id = dz.prefs.can_base
  local id = bit.band(range:range(0, 4):uint(), 0x1FFFFFFF)
  local rel = id - base_id
  local t = CAN_TYPE_OF_OFFSET[bit.rshift(rel, 4)]
  local ft = tree:add(dz, range, "dangerzone CAN FD fragment")
  local data = range:range(5 + 1)  -- after can_id, len, fd flags
  if data:len() ~= CAN_FRAME then
    ft:add_proto_expert_info(E.fragment, "fragment frame of " .. data:len() .. " bytes, not 64")
    return
  end
  local b0 = data:range(0, 1):uint()
  local index, count, tag = bit.rshift(b0, 4), bit.band(b0, 0x0F) + 1, data:range(1, 1):uint()
  ft:add(F.fr_index, data:range(0, 1), index)
  ft:add(F.fr_count, data:range(0, 1), count)
  ft:add(F.fr_tag, data:range(1, 1))
  ft:add(F.fr_data, data:range(2, CAN_FRAG_DATA))
  if count ~= CAN_FRAGMENTS[t] or index >= count or bit.band(rel, 0x0F) ~= index then
    ft:add_proto_expert_info(E.fragment, string.format(
        "fragment %d/%d on CAN ID 0x%03x does not fit PDU type %s", index, count, id,
        TYPE[t] or "?"))
    pinfo.cols.info:append(" [fragment_bad]")
    return
  end
  local key = t .. ":" .. tag
  if not pinfo.visited and done[frame_key] == nil then
    local p = partial[key]
    if p == nil then
      p = { have = 0, n = 0, parts = {} }
      partial[key] = p
    end
    if p.parts[index] == nil then
      p.parts[index] = data:range(2, CAN_FRAG_DATA):bytes():tohex()
      p.n = p.n + 1
    end
    if p.n == count then
      local hex = ""
      for k = 0, count - 1 do hex = hex .. p.parts[k] end
      done[frame_key] = { hex = hex, type = t, frame = pinfo.number }
      partial[key] = nil
    else
      done[frame_key] = false
    end
  end
  local d = done[frame_key]
  if d then
    local ba = ByteArray.new(d.hex)
    local pdu_len = 20 + (PAYLOAD[d.type] or 0)
    local rtvb = ba:tvb("Reassembled dangerzone PDU"):range(0, pdu_len):tvb()
    ft:add(F.fr_done, d.frame):set_generated()
    pinfo.cols.info:append(" | ")
    dissect_pdu(rtvb, pinfo, tree, frame_key,
                " (reassembled from " .. count .. " CAN FD frames)", "can")
  else
    pinfo.cols.info:append(string.format(" | %s fragment %d/%d", TYPE[t], index + 1, count))
  end
end

function cn.dissector(tvb, pinfo, tree)
  pinfo.cols.protocol = "DZ/cannelloni"
  pinfo.cols.info:clear()
  local len = tvb:len()
  local t = tree:add(cn, tvb:range(0, len))
  if len < 5 then
    t:add_proto_expert_info(CE, "shorter than the 5-byte header")
    return len
  end
  t:add(C.version, tvb:range(0, 1))
  t:add(C.op, tvb:range(1, 1))
  t:add(C.seq, tvb:range(2, 1))
  t:add(C.count, tvb:range(3, 2))
  local count = tvb:range(3, 2):uint()
  pinfo.cols.info:append("cannelloni seq=" .. tvb:range(2, 1):uint() .. " frames=" .. count)
  if tvb:range(0, 1):uint() ~= 2 or tvb:range(1, 1):uint() ~= 0 then
    t:add_proto_expert_info(CE, "not a version 2 DATA datagram")
    return len
  end
  local p = 5
  for i = 0, count - 1 do
    if p + 5 > len then
      t:add_proto_expert_info(CE, "truncated before frame " .. i)
      return len
    end
    local raw = tvb:range(p, 4):uint()
    local lb = tvb:range(p + 4, 1):uint()
    local fd = bit.band(lb, 0x80) ~= 0
    local dlen = bit.band(lb, 0x7F)
    local rtr = bit.band(raw, 0x40000000) ~= 0
    local size = 5 + (fd and 1 or 0) + (rtr and 0 or dlen)
    if p + size > len then
      t:add_proto_expert_info(CE, "frame " .. i .. " truncated")
      return len
    end
    local range = tvb:range(p, size)
    local ft = t:add(cn, range, string.format("CAN frame %d: ID 0x%x, %d bytes%s", i,
                                              bit.band(raw, 0x1FFFFFFF), dlen, fd and ", FD" or ""))
    ft:add(C.id, tvb:range(p, 4))
    ft:add(C.eff, tvb:range(p, 4))
    ft:add(C.rtr, tvb:range(p, 4))
    ft:add(C.err, tvb:range(p, 4))
    ft:add(C.fd, tvb:range(p + 4, 1))
    ft:add(C.len, tvb:range(p + 4, 1))
    if fd then ft:add(C.flags, tvb:range(p + 5, 1)) end
    if not rtr and dlen > 0 then
      ft:add(C.data, tvb:range(p + 5 + (fd and 1 or 0), dlen))
    end
    local id = bit.band(raw, 0x1FFFFFFF)
    local rel = id - dz.prefs.can_base
    if fd and bit.band(raw, 0xE0000000) == 0 and rel >= 0 and rel < 0x30 then
      dissect_fragment(tvb, pinfo, ft, range, pinfo.number .. ":" .. i)
    end
    p = p + size
  end
  if p ~= len then t:add_proto_expert_info(CE, (len - p) .. " trailing bytes") end
  return len
end

----------------------------------------------------------------------------------------------
local udp_port = DissectorTable.get("udp.port")
local registered_ports, registered_cn = nil, nil
local function register()
  if registered_ports then udp_port:remove_all(dz) end
  udp_port:add(dz.prefs.udp_ports, dz)
  registered_ports = dz.prefs.udp_ports
  if registered_cn then udp_port:remove(registered_cn, cn) end
  udp_port:add(cn.prefs.port, cn)
  registered_cn = cn.prefs.port
end
function dz.prefs_changed() register() end
function cn.prefs_changed() register() end
function dz.init()
  seq_state, seq_result = {}, {}
  partial, done = {}, {}
end
register()
dz:register_heuristic("udp", dz_heuristic)
