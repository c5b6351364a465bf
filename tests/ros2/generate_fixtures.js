#!/usr/bin/env node
// Writes the byte-level ROS 2 fixtures of tests/ros2 with an independent ROS 2 serialiser
// (@foxglove/rosmsg parses the real .msg files, @foxglove/rosmsg2-serialization writes and reads
// their CDR), after checking that idl/mocam.idl declares every ROS 2 type member for member.
//
//   node tests/ros2/generate_fixtures.js --msg tests/ros2/msg --idl idl/mocam.idl --out FILE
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

// The ROS 2 types idl/mocam.idl declares; Time is a primitive ("time") to @foxglove/rosmsg.
const DECLARED = [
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
  process.stderr.write(`generate_fixtures: ${message}\n`);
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

// "geometry_msgs/msg/Twist" -> its .msg text from the copied definitions.
function msgText(msgDir, fullType) {
  const file = path.join(msgDir, `${fullType}.msg`);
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

function ownFields(msgDir, fullType) {
  const parsed = parse(msgText(msgDir, fullType), { ros2: true, skipTypeFixup: true });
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
    array: field.isArray === true ? (field.arrayLength ?? "unbounded") : null,
  };
}

function normaliseIdlMember(field) {
  let array = null;
  if (field.isArray === true) {
    const lengths = field.arrayLengths ?? [];
    array = lengths.length === 1 ? lengths[0] : lengths.length === 0 ? "unbounded" : lengths;
  }
  return { name: field.name, type: field.type, array };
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
  return notes;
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

function toFixtureValue(defs, value) {
  return mapValue(defs, defs[0].definitions, value, (type, v) => {
    if (type === "float64") return doubleText(v);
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

// JSON round trips lose -0, NaN, the infinities and typed arrays: copy the numbers back.
function restoreNumbers(from, to) {
  for (const key of Object.keys(from)) {
    const v = from[key];
    if (typeof v === "number") {
      to[key] = v;
    } else if (v instanceof Float64Array || Array.isArray(v)) {
      to[key] = Array.from(v);
      restoreNumbers(v, to[key]);
    } else if (v !== null && typeof v === "object") {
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

const VALUE_SETS = {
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

main();
