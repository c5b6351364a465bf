#!/usr/bin/env node
// Writes the byte-level ROS 2 fixtures of tests/ros2 with an independent ROS 2 serialiser
// (@foxglove/rosmsg parses the .msg files, @foxglove/rosmsg2-serialization writes and reads
// their CDR), after checking that idl/mocam.idl declares every ROS 2 type member for member:
// the real upstream messages (ros2/upstream) and mocam's own package (ros2/mocam), whose names
// must also pass rosidl's rules.
//
//   node tests/ros2/generate_fixtures.js --msg ros2 --idl idl/mocam.idl --out FILE
//
// Exit status: 0 written; 1 a check failed (the message says which); 2 bad usage.
// docs/DDS.md, "ROS 2 compatibility, checked", says what the fixtures are for.
"use strict";

const fs = require("fs");
const path = require("path");
const { parse } = require("@foxglove/rosmsg");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");

const SEPARATOR = "=".repeat(80);

// mocam's own messages (ros2/mocam/msg), one per struct of module mocam::msg, in IDL order.
const MOCAM = [
  "mocam/msg/Vec2",
  "mocam/msg/RobotGains",
  "mocam/msg/UnicycleBody",
  "mocam/msg/Shadowee",
  "mocam/msg/Shadower",
  "mocam/msg/Obstacle",
  "mocam/msg/IntegrationSettings",
  "mocam/msg/Scenario",
  "mocam/msg/RobotState",
  "mocam/msg/RunControl",
  "mocam/msg/RejectCounters",
  "mocam/msg/ProcessStatus",
];

// The ROS 2 types idl/mocam.idl declares; Time is a primitive ("time") to @foxglove/rosmsg.
const DECLARED = [
  ...MOCAM,
  "builtin_interfaces/msg/Time",
  "std_msgs/msg/Header",
  "geometry_msgs/msg/Vector3",
  "geometry_msgs/msg/Twist",
  "geometry_msgs/msg/TwistStamped",
  "geometry_msgs/msg/Point",
  "geometry_msgs/msg/Quaternion",
  "geometry_msgs/msg/Pose",
  "geometry_msgs/msg/PoseStamped",
  "geometry_msgs/msg/PoseWithCovariance",
  "geometry_msgs/msg/TwistWithCovariance",
  "nav_msgs/msg/Odometry",
];

function fail(message) {
  process.stderr.write(`${path.basename(process.argv[1] ?? "generate_fixtures", ".js")}: ${message}\n`);
  process.exit(1);
}

function parseArgs(argv) {
  const args = {};
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i];
    if (!["--msg", "--idl", "--out"].includes(key) || i + 1 >= argv.length) {
      process.stderr.write("usage: generate_fixtures.js --msg DIR --idl FILE --out FILE\n");
      process.exit(2);
    }
    args[key.slice(2)] = argv[i + 1];
  }
  if (!args.msg || !args.idl || !args.out) {
    process.stderr.write("usage: generate_fixtures.js --msg DIR --idl FILE --out FILE\n");
    process.exit(2);
  }
  return args;
}

// "geometry_msgs/msg/Twist" -> its .msg text: ROOT/mocam/msg/*.msg for mocam's own package,
// ROOT/upstream/<pkg>/msg/*.msg (copies of the real ones) for the others.
function msgText(msgDir, fullType) {
  const own = fullType.startsWith("mocam/");
  const file = path.join(msgDir, own ? "" : "upstream", `${fullType}.msg`);
  try {
    return fs.readFileSync(file, "utf8");
  } catch (e) {
    return fail(`${file}: cannot read the definition of ${fullType} (${e.message})`);
  }
}

// A field type of a .msg file in package `pkg` as a full name "pkg/msg/Type", or null for a
// primitive (time, string, float64, ...).
function fullTypeOf(pkg, field) {
  if (!field.isComplex) return null;
  const parts = field.type.split("/");
  if (parts.length === 1) return `${pkg}/msg/${parts[0]}`;
  if (parts.length === 2) return `${parts[0]}/msg/${parts[1]}`;
  return field.type;
}

// The .msg of `fullType` parsed on its own; a line @foxglove/rosmsg rejects (it checks field
// and constant names as rosidl does) fails with the file's name.
function parseOwn(msgDir, fullType) {
  try {
    return parse(msgText(msgDir, fullType), { ros2: true, skipTypeFixup: true });
  } catch (e) {
    return fail(`${fullType}.msg: ${e.message}`);
  }
}

function ownFields(msgDir, fullType) {
  const parsed = parseOwn(msgDir, fullType);
  return parsed[0].definitions.filter((f) => f.isConstant !== true);
}

// The definition @foxglove/rosmsg2-serialization takes: the root .msg followed by every type it
// uses, each as "MSG: pkg/Type" (the layout of rosbag2's and MCAP's concatenated definitions).
function concatenatedDefinition(msgDir, rootType) {
  const seen = new Set([rootType]);
  const order = [];
  const queue = [rootType];
  while (queue.length > 0) {
    const type = queue.shift();
    const pkg = type.split("/")[0];
    for (const field of ownFields(msgDir, type)) {
      const dep = fullTypeOf(pkg, field);
      if (dep !== null && !seen.has(dep)) {
        seen.add(dep);
        order.push(dep);
        queue.push(dep);
      }
    }
  }
  let text = msgText(msgDir, rootType);
  for (const dep of order) {
    const [pkg, , name] = dep.split("/");
    text += `\n${SEPARATOR}\nMSG: ${pkg}/${name}\n${msgText(msgDir, dep)}`;
  }
  return parse(text, { ros2: true });
}

// --- member-for-member comparison of the .msg files with idl/mocam.idl ------------------------

function normaliseMsgMember(pkg, field) {
  let type = field.type;
  if (type === "time") type = "builtin_interfaces/msg/Time";
  const full = fullTypeOf(pkg, field);
  if (full !== null) type = full;
  return {
    name: field.name,
    type: type.replace(/\//g, "::"),
    array: field.isArray === true ? (field.arrayLength ?? field.arrayUpperBound ?? "unbounded") : null,
    bound: field.upperBound ?? null,
  };
}

function normaliseIdlMember(field) {
  let array = null;
  if (field.isArray === true) {
    const lengths = field.arrayLengths ?? [];
    array = lengths.length === 1 ? lengths[0]
      : lengths.length === 0 ? (field.arrayUpperBound ?? "unbounded") : lengths;
  }
  return { name: field.name, type: field.type, array, bound: field.upperBound ?? null };
}

function compareWithIdl(msgDir, idlFile) {
  let idl;
  try {
    idl = parseIDL(fs.readFileSync(idlFile, "utf8"));
  } catch (e) {
    return fail(`${idlFile}: ${e.message}`);
  }
  const notes = [];
  for (const fullType of DECLARED) {
    const idlName = fullType.replace(/\//g, "::");
    const struct = idl.find((d) => d.name === idlName && d.aggregatedKind === "struct");
    if (struct === undefined) fail(`${idlFile}: no struct ${idlName} (ROS 2 ${fullType})`);
    const pkg = fullType.split("/")[0];
    const fields = ownFields(msgDir, fullType);
    const fromMsg = fields.map((f) => normaliseMsgMember(pkg, f));
    const fromIdl = struct.definitions.filter((f) => f.isConstant !== true).map(normaliseIdlMember);
    const a = JSON.stringify(fromMsg);
    const b = JSON.stringify(fromIdl);
    if (a !== b) {
      fail(`${idlFile}: ${idlName} differs from ${fullType}.msg\n  .msg: ${a}\n  idl:  ${b}`);
    }
    for (const f of fields) {
      if (f.defaultValue !== undefined) {
        notes.push(`${fullType}.${f.name} defaults to ${f.defaultValue} in ROS 2`);
      }
    }
  }
  compareMocamPackage(msgDir, idlFile, idl);
  return notes;
}

// rosidl's rules (rosidl_adapter/parser.py): a field name is lower snake_case without a double
// or trailing underscore, a constant upper case, a message PascalCase; and no field may be a
// keyword of the languages rosidl generates (C, C++, Python) or of IDL, which it goes through.
const FIELD_NAME = /^(?!.*__)(?!.*_$)[a-z][a-z0-9_]*$/;
const CONSTANT_NAME = /^[A-Z]([A-Z0-9_]?[A-Z0-9]+)*$/;
const MESSAGE_NAME = /^[A-Z][A-Za-z0-9]*$/;
const RESERVED = new Set([
  // C and C++
  "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break",
  "case", "catch", "char", "char16_t", "char32_t", "class", "compl", "const", "constexpr",
  "const_cast", "continue", "decltype", "default", "delete", "do", "double", "dynamic_cast",
  "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
  "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr",
  "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
  "restrict", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast",
  "struct", "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef",
  "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t",
  "while", "xor", "xor_eq",
  // Python
  "as", "assert", "async", "await", "def", "del", "elif", "except", "finally", "from", "global",
  "import", "in", "is", "lambda", "none", "nonlocal", "pass", "raise", "with", "yield",
  // IDL
  "abstract", "any", "attribute", "boolean", "component", "connector", "consumes", "context",
  "custom", "emits", "eventtype", "exception", "factory", "finder", "fixed", "getraises",
  "getter", "home", "import", "interface", "local", "manages", "map", "mirrorport", "module",
  "multiple", "native", "object", "octet", "oneway", "out", "inout", "port", "porttype",
  "primarykey", "private", "provides", "public", "publishes", "raises", "readonly", "sequence",
  "setraises", "string", "supports", "truncatable", "typeid", "typename", "typeprefix",
  "uses", "valuebase", "valuetype", "wchar", "wstring", "int8", "uint8", "int16", "uint16",
  "int32", "uint32", "int64", "uint64",
]);

// mocam's own package: exactly one .msg per struct of module mocam::msg, every name by rosidl's
// rules, and every constant of the module in the messages that use it, with its type and value.
function compareMocamPackage(msgDir, idlFile, idl) {
  const structs = idl.filter((d) => d.aggregatedKind === "struct" && d.name.startsWith("mocam::msg::"))
    .map((d) => d.name.replace(/::/g, "/"));
  if (JSON.stringify(structs) !== JSON.stringify(MOCAM)) {
    fail(`${idlFile}: the structs of module mocam::msg (${structs.join(", ")}) are not the ` +
         `messages of ros2/mocam/msg (${MOCAM.join(", ")})`);
  }
  const dir = path.join(msgDir, "mocam", "msg");
  const files = fs.readdirSync(dir).filter((f) => f.endsWith(".msg")).map((f) => `mocam/msg/${f.slice(0, -4)}`);
  if (JSON.stringify([...files].sort()) !== JSON.stringify([...MOCAM].sort())) {
    fail(`${dir}: holds ${files.join(", ")}, expected ${MOCAM.join(", ")}`);
  }
  const module = idl.find((d) => d.name === "mocam::msg" && d.aggregatedKind === "module");
  const idlConstants = new Map((module?.definitions ?? []).filter((d) => d.isConstant === true)
    .map((d) => [d.name, d]));
  const used = new Set();
  for (const fullType of MOCAM) {
    const name = fullType.split("/")[2];
    if (!MESSAGE_NAME.test(name)) fail(`${fullType}: rosidl rejects the message name ${name}`);
    const parsed = parseOwn(msgDir, fullType);
    for (const f of parsed[0].definitions) {
      if (f.isConstant === true) {
        if (!CONSTANT_NAME.test(f.name)) fail(`${fullType}: rosidl rejects the constant name ${f.name}`);
        const c = idlConstants.get(f.name);
        if (c === undefined) fail(`${fullType}: constant ${f.name} is not in module mocam::msg of ${idlFile}`);
        if (c.type !== f.type || c.value !== f.value) {
          fail(`${fullType}: ${f.type} ${f.name}=${f.value}, but ${idlFile} has ${c.type} ${c.name} = ${c.value}`);
        }
        used.add(f.name);
      } else {
        if (!FIELD_NAME.test(f.name)) {
          fail(`${fullType}: rosidl rejects the field name ${f.name} (lower snake_case: ${FIELD_NAME})`);
        }
        if (RESERVED.has(f.name)) fail(`${fullType}: the field name ${f.name} is a reserved word`);
      }
    }
  }
  for (const name of idlConstants.keys()) {
    if (!used.has(name)) fail(`${idlFile}: constant mocam::msg::${name} is in no message of ros2/mocam/msg`);
  }
}

// --- values ------------------------------------------------------------------------------------

// Doubles go into the fixture file as text that strtod reads back to the same bits.
function doubleText(x) {
  if (Object.is(x, -0)) return "-0";
  if (Number.isNaN(x)) return "NaN";
  return String(x);  // shortest round-trip form; "Infinity", "-Infinity"
}

function sameDouble(a, b) {
  return Object.is(a, b);  // -0 differs from 0; NaN equals NaN
}

// Walks `value` along definition `fields` (of the parsed definitions `defs`), calling
// leaf(type, value, path) for every primitive and returning a tree of the results.
function mapValue(defs, fields, value, leaf, at) {
  const out = {};
  for (const field of fields) {
    if (field.isConstant === true) continue;
    const v = value?.[field.name];
    const p = `${at}${field.name}`;
    if (field.isArray === true) {
      out[field.name] = Array.from(v ?? [], (e, i) => mapLeafOrStruct(defs, field, e, leaf, `${p}[${i}]`));
    } else {
      out[field.name] = mapLeafOrStruct(defs, field, v, leaf, p);
    }
  }
  return out;
}

function mapLeafOrStruct(defs, field, v, leaf, p) {
  if (field.isComplex === true) {
    const def = defs.find((d) => d.name === field.type);
    return mapValue(defs, def.definitions, v, leaf, `${p}.`);
  }
  if (field.type === "time") {
    return { sec: leaf("int32", v?.sec, `${p}.sec`), nanosec: leaf("uint32", v?.nanosec, `${p}.nanosec`) };
  }
  return leaf(field.type, v, p);
}

// A value the .msg cannot carry (a string longer than its bound, a missing member) is a broken
// fixture: the serialiser would write it regardless.
function checkValue(defs, fields, value, at) {
  for (const field of fields) {
    if (field.isConstant === true) continue;
    const p = `${at}${field.name}`;
    const v = value?.[field.name];
    if (v === undefined) fail(`fixture value ${p} is missing`);
    const items = field.isArray === true ? Array.from(v) : [v];
    items.forEach((e, i) => {
      const q = field.isArray === true ? `${p}[${i}]` : p;
      if (field.isComplex === true) {
        checkValue(defs, defs.find((d) => d.name === field.type).definitions, e, `${q}.`);
      } else if (field.type === "string" && field.upperBound !== undefined &&
                 Buffer.byteLength(e, "utf8") > field.upperBound) {
        fail(`fixture value ${q} has ${Buffer.byteLength(e, "utf8")} bytes, bound ${field.upperBound}`);
      } else if ((field.type === "int64" || field.type === "uint64") && typeof e !== "bigint") {
        fail(`fixture value ${q} must be a BigInt`);
      }
    });
  }
}

function toFixtureValue(defs, value) {
  return mapValue(defs, defs[0].definitions, value, (type, v) => {
    if (type === "float64") return doubleText(v);
    if (type === "int64" || type === "uint64") return v.toString();  // beyond a JSON number
    return v;
  }, "");
}

// Every leaf of `expected` equals the one of `actual` (doubles bit for bit).
function differences(defs, expected, actual) {
  const flat = (value) => {
    const leaves = [];
    mapValue(defs, defs[0].definitions, value, (type, v, p) => leaves.push([p, type, v]), "");
    return leaves;
  };
  const e = flat(expected);
  const a = flat(actual);
  const out = [];
  if (e.length !== a.length) return [`${e.length} leaves expected, ${a.length} read`];
  for (let i = 0; i < e.length; ++i) {
    const [p, type, ev] = e[i];
    const av = a[i][2];
    const same = type === "float64" ? sameDouble(ev, av) : ev === av;
    if (!same) out.push(`${p}: expected ${JSON.stringify(doubleText(ev))}, read ${JSON.stringify(av)}`);
  }
  return out;
}

// @foxglove/cdr 3.5.0 writes a string's UTF-16 length instead of its UTF-8 byte count and cuts
// a non-ASCII string short (CdrWriter.string; fixed upstream in foxglove/cdr#35, unreleased).
// Such a string is written as a placeholder of the same byte count, whose bytes are then
// replaced by the string's UTF-8; the reader (which decodes correctly) checks the result.
function writeMessage(writer, value) {
  const replacements = [];
  let marker = 1;
  const patched = JSON.parse(JSON.stringify(value, (key, v) => {
    if (typeof v === "bigint") return null;  // restored below
    if (typeof v === "string" && /[^\x00-\x7f]/.test(v)) {
      const utf8 = Buffer.from(v, "utf8");
      const fill = marker++;
      replacements.push({ fill, utf8 });
      return String.fromCharCode(fill).repeat(utf8.length);
    }
    return v;
  }));
  restoreNumbers(value, patched);
  const bytes = Buffer.from(writer.writeMessage(patched));
  for (const { fill, utf8 } of replacements) {
    const pattern = Buffer.alloc(4 + utf8.length + 1, fill);
    pattern.writeUInt32LE(utf8.length + 1, 0);
    pattern[4 + utf8.length] = 0;
    const at = bytes.indexOf(pattern);
    if (at < 0 || bytes.indexOf(pattern, at + 1) >= 0) fail("cannot place a non-ASCII string");
    utf8.copy(bytes, at + 4);
  }
  return bytes;
}

// JSON round trips lose -0, NaN, the infinities, 64-bit integers (BigInt) and typed arrays:
// copy the numbers back.
function restoreNumbers(from, to) {
  for (const key of Object.keys(from)) {
    const v = from[key];
    if (typeof v === "number" || typeof v === "bigint") {
      to[key] = v;
    } else if (v instanceof Float64Array) {
      to[key] = Array.from(v);
    } else if (v !== null && typeof v === "object") {  // a struct or an array (of structs)
      restoreNumbers(v, to[key]);
    }
  }
}

// --- value sets --------------------------------------------------------------------------------

const EXTREMES = [-0, 5e-324, -1.7976931348623157e308, Infinity, -Infinity, NaN,
                  2.2250738585072014e-308, 0.1, -1e-300, 1.7976931348623157e308];
const NON_ASCII = "wörld/基準/🤖";

const vec = (x, y, z) => ({ x, y, z });
const quat = (x, y, z, w) => ({ x, y, z, w });
const twist = (l, a) => ({ linear: l, angular: a });
const header = (sec, nanosec, frame_id) => ({ stamp: { sec, nanosec }, frame_id });
const pose = (p, q) => ({ position: p, orientation: q });
const yaw = (psi) => quat(0, 0, Math.sin(psi / 2), Math.cos(psi / 2));
const covariance = (f) => Array.from({ length: 36 }, (_, i) => f(i));
const ZERO_TWIST = twist(vec(0, 0, 0), vec(0, 0, 0));
const TYPICAL_TWIST = twist(vec(0.22, 0, 0), vec(0, 0, -1.3));
const DISTINCT_TWIST = twist(vec(0.5, -0.25, 0.125), vec(0.01, -0.02, 1.5));
const EXTREME_TWIST = twist(vec(-0, 5e-324, -1.7976931348623157e308), vec(Infinity, -Infinity, NaN));
const EXTREME_TWIST_2 = twist(vec(2.2250738585072014e-308, 0.1, -1e-300),
                              vec(1.7976931348623157e308, -123456.789, Math.PI));
const ZERO_POSE = pose(vec(0, 0, 0), quat(0, 0, 0, 0));
const TYPICAL_POSE = pose(vec(1.5, -2.25, 0), yaw(0.5));
const EXTREME_POSE = pose(vec(-0, 5e-324, -1.7976931348623157e308), quat(Infinity, -Infinity, NaN, 0.1));
// Frame ids of 0..7 bytes put every padding before the next 8-byte member.
const PADDING_FRAMES = ["", "a", "ab", "abc", "abcd", "abcde", "abcdef", "abcdefg"];
const LONG = (n, seed) => Array.from({ length: n }, (_, i) => "abcdefghijklmnopqrstuvwxyz0123456789/_"[(i * 7 + seed) % 38]).join("");

// --- mocam's own messages ----------------------------------------------------------------------

const U64_MAX = 18446744073709551615n;
const I64_MIN = -9223372036854775808n;
const I64_MAX = 9223372036854775807n;
const ID64 = LONG(64, 1).replace(/[^a-z0-9]/g, "x");  // a robot id exactly at its bound
const v2 = (x, y) => ({ x, y });
const gains = (alpha, beta, gamma, delta_x, delta_y) => ({ alpha, beta, gamma, delta_x, delta_y });
const unicycle = (look_ahead, has_max_turn_rate, max_turn_rate, has_heading, heading) =>
  ({ look_ahead, has_max_turn_rate, max_turn_rate, has_heading, heading });
const HOLONOMIC_BODY = unicycle(0, false, 0, false, 0);
const shadowee = (id, n, extra = {}) => ({
  id, initial_position: v2(n, -n / 2), target: v2(10 + n, 5.5), target_radius: 0.25 * n,
  gains: gains(1, 0.5, 0, 2, 2.5), safety_radius: 0.1, has_max_speed: n % 2 === 1,
  max_speed: 0.75 + n, kinematics: 0, unicycle: HOLONOMIC_BODY, observed: false, ...extra,
});
const shadower = (id, chases, n, extra = {}) => ({
  id, focal_point: v2(-n, 2 * n), chases, initial_r: 3 + n, initial_theta: Math.PI / (n + 2),
  gains: gains(1.5, 0.25, 0.125, 3, 3.5), safety_radius: 0.2, has_max_speed: true,
  max_speed: 1.25, kinematics: 1, unicycle: unicycle(0.1, true, 2.5, n % 2 === 0, -0.5 * n),
  ...extra,
});
const obstacle = (id, x, y, radius) => ({ id, center: v2(x, y), radius });
const integration = (extra = {}) => ({
  method: 0, step_s: 0.01, t_max_s: 60, record_interval_s: 0.1, abs_tol: 1e-9, rel_tol: 1e-6,
  stop_when_converged: true, stall_time_s: 5, stall_speed: 0.001, stall_l_rate: 0.001,
  stop_when_stalled: false, ...extra,
});
const scenario = (extra = {}) => ({
  run_id: 42n, mode: 0, control_rate_hz: 20, time_scale: 1, stale_timeout_ms: 500,
  start_unix_ns: 1766340000123456789n, recorded: true, version: 1, name: "paper1",
  description: "two prey, two predators", source: "tests/scenarios/paper1.yaml",
  shadowees: [shadowee("prey", 1), shadowee("prey2", 2)],
  shadowers: [shadower("hunter", "prey", 1), shadower("hunter2", "prey2", 2)],
  obstacles: [obstacle("rock", 3, 4, 0.5)], eta: 0.5, capture_radius: 0.05,
  integration: integration(), ...extra,
});
const rejected = (f) => ({
  non_finite: f(0), unknown_robot: f(1), wrong_role: f(2), wrong_topic: f(3), wrong_sender: f(4),
  unknown_sender: f(5), wrong_run: f(6), out_of_order: f(7), foreign_incarnation: f(8),
});
const robotState = (extra = {}) => ({
  robot_id: "prey", role: 0, run_id: 42n, incarnation: 0x1234abcd5678ef01n, sequence_number: 7n,
  step: 6n, stage: 255, t: 0.06, x: 1.25, y: -0.5, vx: 0.3, vy: -0.1, ux: 0.3, uy: -0.1, r: 0,
  theta: 0, heading: 0, stamp_unix_ns: 1766340000500000000n, health: 0, reason: "", ...extra,
});
const runControl = (extra = {}) => ({
  run_id: 42n, sequence_number: 1n, command: 0, t: 0, step: 0n,
  stamp_unix_ns: 1766340000000000000n, reason: "", ...extra,
});
const processStatus = (extra = {}) => ({
  process_name: "mocam/agent/prey", role: 1, robot_id: "prey", run_id: 42n, state: 2, reason: "",
  step: 100n, rejected: rejected(() => 0n), stamp_unix_ns: 1766340001000000000n, ...extra,
});

const MOCAM_VALUE_SETS = {
  "mocam/msg/Scenario": [
    ["zeros", {
      run_id: 0n, mode: 0, control_rate_hz: 0, time_scale: 0, stale_timeout_ms: 0,
      start_unix_ns: 0n, recorded: false, version: 0, name: "", description: "", source: "",
      shadowees: [], shadowers: [], obstacles: [], eta: 0, capture_radius: 0,
      integration: integration({ step_s: 0, t_max_s: 0, record_interval_s: 0, abs_tol: 0,
        rel_tol: 0, stop_when_converged: false, stall_time_s: 0, stall_speed: 0, stall_l_rate: 0 }),
    }],
    ["typical", scenario()],
    // Several robots of both kinds and obstacles, ids of every length 0..7 mod 8 (padding).
    ["many", scenario({
      mode: 1, source: "",
      shadowees: ["p", "p2", "p03", "p004", "p0005"].map((id, n) => shadowee(id, n + 1,
        { kinematics: n % 2, unicycle: n % 2 ? unicycle(0.05 * n, true, 1 + n, true, n) : HOLONOMIC_BODY,
          observed: n === 4 })),
      shadowers: ["h", "h2", "h03", "h0004", "h00005", "h000006", "h0000007"].map((id, n) =>
        shadower(id, ["p", "p2", "p03", "p004", "p0005"][n % 5], n)),
      obstacles: ["", "o", "o2", "o03", "o004", "o0005", "o00006", "o000007", "o0000008"]
        .map((id, n) => obstacle(id, n * 1.5, -n, 0.1 * n)),
      integration: integration({ method: 1, stop_when_stalled: true }),
    })],
    ["extreme", scenario({
      run_id: U64_MAX, mode: 255, control_rate_hz: 1.7976931348623157e308, time_scale: 5e-324,
      stale_timeout_ms: 4294967295, start_unix_ns: I64_MIN, version: -2147483648,
      shadowees: [shadowee(ID64, 1, { initial_position: v2(-0, NaN), target: v2(Infinity, -Infinity),
        target_radius: 2.2250738585072014e-308, gains: gains(...EXTREMES.slice(0, 5)),
        kinematics: 255, unicycle: unicycle(...[NaN, true, -0, true, -1.7976931348623157e308]),
        observed: true })],
      shadowers: [shadower(ID64, ID64, 3, { initial_r: -1e-300, initial_theta: NaN,
        gains: gains(...EXTREMES.slice(5, 10)), kinematics: 255 })],
      obstacles: [obstacle(ID64, Infinity, -0, NaN)], eta: -Infinity, capture_radius: 0.1,
      integration: integration({ method: 255, step_s: 5e-324, t_max_s: Infinity, abs_tol: NaN,
        rel_tol: -0, stall_l_rate: 1.7976931348623157e308 }),
    })],
    ["extreme-2", scenario({ run_id: 1n, start_unix_ns: I64_MAX, version: 2147483647 })],
    ["non-ascii", scenario({ name: "Verfolgung über 基準 🤖", description: "λ → η ≥ 0; «proie»",
      source: "/home/рабочий/сценарий.yaml" })],
    ["long", scenario({ name: LONG(300, 2), description: LONG(5000, 4), source: LONG(1024, 6) })],
  ],
  "mocam/msg/RobotState": [
    ["zeros", robotState({ robot_id: "", run_id: 0n, incarnation: 0n, sequence_number: 0n,
      step: 0n, stage: 0, t: 0, x: 0, y: 0, vx: 0, vy: 0, ux: 0, uy: 0, stamp_unix_ns: 0n })],
    ["typical", robotState()],
    ["shadower", robotState({ robot_id: "hunter", role: 1, stage: 2, r: 3.5, theta: 0.25,
      heading: -1.5, health: 1, reason: "stale: prey older than 500 ms" })],
    ["extreme", robotState({ robot_id: ID64, role: 255, run_id: U64_MAX, incarnation: U64_MAX,
      sequence_number: U64_MAX, step: U64_MAX, stage: 255, t: EXTREMES[0], x: EXTREMES[1],
      y: EXTREMES[2], vx: EXTREMES[3], vy: EXTREMES[4], ux: EXTREMES[5], uy: EXTREMES[6],
      r: EXTREMES[7], theta: EXTREMES[8], heading: EXTREMES[9], stamp_unix_ns: I64_MIN,
      health: 255, reason: LONG(128, 9) })],
    ["extreme-2", robotState({ stamp_unix_ns: I64_MAX, t: -1.7976931348623157e308 })],
    ["non-ascii", robotState({ health: 1, reason: "Eingabe veraltet: 基準 🤖" })],
    ...PADDING_FRAMES.map((id, n) => [`padding-${n}`, robotState({ robot_id: id, reason: id })]),
  ],
  "mocam/msg/RunControl": [
    ["zeros", runControl({ run_id: 0n, sequence_number: 0n, stamp_unix_ns: 0n })],
    ["start", runControl()],
    ["stop", runControl({ sequence_number: 2n, command: 3, t: 12.5, step: 1250n,
      reason: "stopped by the operator" })],
    ["done", runControl({ sequence_number: 3n, command: 4, t: 60, step: 6000n,
      reason: "converged" })],
    ["extreme", runControl({ run_id: U64_MAX, sequence_number: U64_MAX, command: 255, t: NaN,
      step: U64_MAX, stamp_unix_ns: I64_MIN, reason: LONG(256, 8) })],
    ["extreme-2", runControl({ t: -0, stamp_unix_ns: I64_MAX, reason: "Abbruch: Roboter ausgefallen ⚠" })],
  ],
  "mocam/msg/ProcessStatus": [
    ["zeros", processStatus({ process_name: "", role: 0, robot_id: "", run_id: 0n, state: 0,
      step: 0n, stamp_unix_ns: 0n })],
    ["typical", processStatus()],
    ["coordinator", processStatus({ process_name: "mocam/coordinator", role: 0, robot_id: "",
      state: 1, step: 0n })],
    ["failed", processStatus({ state: 5, reason: "scenario rejected: robot 'prey' not in fleet",
      rejected: rejected((i) => BigInt(i + 1) * 1000n) })],
    ["extreme", processStatus({ process_name: `mocam/agent/${LONG(84, 7)}`, role: 255,
      robot_id: ID64, run_id: U64_MAX, state: 255, reason: LONG(256, 10), step: U64_MAX,
      rejected: rejected(() => U64_MAX), stamp_unix_ns: I64_MIN })],
    ["non-ascii", processStatus({ state: 3, reason: "wartet auf 基準 🤖" })],
    ...PADDING_FRAMES.map((id, n) => [`padding-${n}`, processStatus({ process_name: id, robot_id: id, reason: id })]),
  ],
};

const VALUE_SETS = {
  ...MOCAM_VALUE_SETS,
  "geometry_msgs/msg/Twist": [
    ["zeros", ZERO_TWIST],
    ["typical", TYPICAL_TWIST],
    ["distinct", DISTINCT_TWIST],
    ["extreme", EXTREME_TWIST],
    ["extreme-2", EXTREME_TWIST_2],
  ],
  "geometry_msgs/msg/TwistStamped": [
    ["zeros", { header: header(0, 0, ""), twist: ZERO_TWIST }],
    ["typical", { header: header(1766340000, 123456789, "base_link"), twist: TYPICAL_TWIST }],
    ["extreme", { header: header(-2147483648, 4294967295, ""), twist: EXTREME_TWIST }],
    ["extreme-2", { header: header(2147483647, 999999999, "world"), twist: EXTREME_TWIST_2 }],
    ["non-ascii", { header: header(1, 2, NON_ASCII), twist: DISTINCT_TWIST }],
    ["long", { header: header(3, 4, LONG(1000, 0)), twist: DISTINCT_TWIST }],
    ...PADDING_FRAMES.map((f, n) => [`padding-${n}`, { header: header(5, 6, f), twist: DISTINCT_TWIST }]),
  ],
  "geometry_msgs/msg/PoseStamped": [
    ["zeros", { header: header(0, 0, ""), pose: ZERO_POSE }],
    ["typical", { header: header(1766340000, 500000000, "world"), pose: TYPICAL_POSE }],
    ["extreme", { header: header(-2147483648, 4294967295, "world"), pose: EXTREME_POSE }],
    ["non-ascii", { header: header(7, 8, NON_ASCII), pose: TYPICAL_POSE }],
    ["long", { header: header(9, 10, LONG(300, 3)), pose: TYPICAL_POSE }],
    ...PADDING_FRAMES.map((f, n) => [`padding-${n}`, { header: header(11, 12, f), pose: TYPICAL_POSE }]),
  ],
  "nav_msgs/msg/Odometry": [
    ["zeros", {
      header: header(0, 0, ""), child_frame_id: "",
      pose: { pose: ZERO_POSE, covariance: covariance(() => 0) },
      twist: { twist: ZERO_TWIST, covariance: covariance(() => 0) },
    }],
    ["typical", {
      header: header(1766340000, 20000000, "odom"), child_frame_id: "base_link",
      pose: { pose: TYPICAL_POSE, covariance: covariance((i) => (i + 1) * 0.001 + i * 1e-7) },
      twist: { twist: TYPICAL_TWIST, covariance: covariance((i) => -(i + 1) * 0.5 - i * 1e-9) },
    }],
    ["extreme", {
      header: header(-2147483648, 4294967295, "odom"), child_frame_id: "base_footprint",
      pose: { pose: EXTREME_POSE, covariance: covariance((i) => EXTREMES[i % EXTREMES.length]) },
      twist: { twist: EXTREME_TWIST_2, covariance: covariance((i) => EXTREMES[(i + 3) % EXTREMES.length] * (i % 2 ? -1 : 1)) },
    }],
    ["non-ascii", {
      header: header(13, 14, "карта"), child_frame_id: NON_ASCII,
      pose: { pose: TYPICAL_POSE, covariance: covariance((i) => i) },
      twist: { twist: DISTINCT_TWIST, covariance: covariance((i) => -i) },
    }],
    ["long", {
      header: header(15, 16, LONG(256, 5)), child_frame_id: LONG(1000, 11),
      pose: { pose: TYPICAL_POSE, covariance: covariance((i) => i / 7) },
      twist: { twist: DISTINCT_TWIST, covariance: covariance((i) => -i / 3) },
    }],
    ...[["", "a"], ["ab", "abc"], ["abcd", "abcdefg"], ["abcdefg", ""]].map(([f, c], n) => [`padding-${n}`, {
      header: header(17, 18, f), child_frame_id: c,
      pose: { pose: TYPICAL_POSE, covariance: covariance((i) => i + 0.5) },
      twist: { twist: TYPICAL_TWIST, covariance: covariance((i) => i - 0.5) },
    }]),
  ],
};

// --- main --------------------------------------------------------------------------------------

function hexLines(bytes) {
  const lines = [];
  for (let i = 0; i < bytes.length; i += 16) lines.push(bytes.subarray(i, i + 16).toString("hex"));
  return lines;
}

function main() {
  const args = parseArgs(process.argv.slice(2));
  const notes = compareWithIdl(args.msg, args.idl);
  const versions = {};
  for (const pkg of ["@foxglove/rosmsg", "@foxglove/rosmsg2-serialization", "@foxglove/cdr",
                     "@foxglove/omgidl-parser"]) {
    versions[pkg] = require(`${pkg}/package.json`).version;
  }
  const fixtures = [];
  for (const [type, sets] of Object.entries(VALUE_SETS)) {
    const defs = concatenatedDefinition(args.msg, type);
    const writer = new MessageWriter(defs);
    const reader = new MessageReader(defs);
    for (const [name, value] of sets) {
      checkValue(defs, defs[0].definitions, value, `${type} ${name}: `);
      const bytes = writeMessage(writer, value);
      const diff = differences(defs, value, reader.readMessage(bytes));
      if (diff.length > 0) fail(`${type} ${name}: the serialiser's own reader disagrees:\n  ${diff.join("\n  ")}`);
      fixtures.push({ type, name, value: toFixtureValue(defs, value), cdr: hexLines(bytes) });
    }
  }
  const out = {
    generator: "tests/ros2/generate_fixtures.js (docs/DDS.md, \"ROS 2 compatibility, checked\")",
    serialiser: versions,
    encoding: "cdr: the serialized payload as on the wire, 4-byte encapsulation header (CDR_LE) first; float64 values as text that strtod reads back bit for bit",
    idl_matches_msg: DECLARED,
    notes,
    fixtures,
  };
  fs.writeFileSync(args.out, `${JSON.stringify(out, null, 1)}\n`);
}

if (require.main === module) main();

// For check_definitions.js, which serialises the same fixtures with other definitions.
module.exports = { fail, msgText, mapValue, differences, writeMessage, hexLines, doubleText };
