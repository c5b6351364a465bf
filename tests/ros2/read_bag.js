#!/usr/bin/env node
// An independent reader of rosbag2 SQLite bags, for checking the bags mocam writes with code
// that is not mocam's: @foxglove/rosbag2-web (SQLite through sql.js, pure wasm) opens the
// database, @foxglove/rosmsg parses the message definitions and @foxglove/rosmsg2-serialization
// decodes every CDR payload.
//
//   node tests/ros2/read_bag.js BAG [--msg DIR]...
//
// BAG is a bag directory (every *.db3 in it is read, in name order; metadata.yaml is not used:
// the point is to read what the database holds) or one .db3 file. A topic's type is decoded
// with the definition the bag embeds (table message_definitions, encoding ros2msg); a bag
// without one (schema < 4) needs --msg DIR, a folder of DIR/<pkg>/msg/<Type>.msg files (the
// layout of tests/ros2/msg), whose dependencies are resolved in the same folders.
//
// Output on stdout, one JSON document:
//   {
//     "bag": "<BAG as given>",
//     "files": ["<name>.db3", ...],
//     "message_count": N,
//     "start_ns": "<earliest timestamp>", "end_ns": "<latest>",   (strings: int64 ns)
//     "topics": [{"name", "type", "serialization_format", "count",
//                 "offered_qos_profiles": <number of profiles>,
//                 "definition": "embedded" | "msg" | null}, ...],            (topics table order)
//     "messages": [{"topic", "timestamp_ns": "<ns>", "size": <bytes>,
//                   "data": {<decoded fields>}, "trailing_bytes": <n>} ...]  (storage order)
//   }
// In "data", int64/uint64 values are decimal strings, typed arrays plain arrays, NaN and
// ±Infinity the strings "NaN", "Infinity", "-Infinity". A message that cannot be decoded has
// "data": null and "error": "<why>". "trailing_bytes" counts the payload's bytes after the
// decoded message (CDR ignores them; a writer may pad the payload to 4 bytes, so 0 to 3 is
// normal and more means payload and definition disagree).
//
// A bag left by a killed writer keeps its last commits in <file>.db3-wal, which sql.js does not
// read: open it once with sqlite3 (or BagReader) to fold the WAL in first.
//
// Exit status: 0 every message decoded; 1 some message could not be decoded (see "error");
// 2 bad usage, or the bag cannot be opened.
"use strict";

const fs = require("fs");
const path = require("path");
const { SqliteSqljs } = require("@foxglove/rosbag2-web");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

const SEPARATOR = "=".repeat(80);

function usage(message) {
  if (message) process.stderr.write(`read_bag: ${message}\n`);
  process.stderr.write("usage: read_bag.js BAG_DIR_OR_DB3 [--msg DIR]...\n");
  process.exit(2);
}

function parseArgs(argv) {
  const args = { bag: null, msgDirs: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === "--msg") {
      if (i + 1 >= argv.length) usage("--msg needs a folder");
      args.msgDirs.push(argv[++i]);
    } else if (args.bag === null && !argv[i].startsWith("--")) {
      args.bag = argv[i];
    } else {
      usage(`unexpected argument '${argv[i]}'`);
    }
  }
  if (args.bag === null) usage("no bag given");
  return args;
}

function databaseFiles(bag) {
  let stat;
  try {
    stat = fs.statSync(bag);
  } catch (e) {
    usage(`${bag}: ${e.message}`);
  }
  if (!stat.isDirectory()) return [bag];
  const files = fs.readdirSync(bag).filter((f) => f.endsWith(".db3")).sort();
  if (files.length === 0) usage(`${bag}: no .db3 file`);
  return files.map((f) => path.join(bag, f));
}

// "pkg/msg/Type" (or "pkg/Type") → its .msg text from the --msg folders, or null.
function msgText(msgDirs, type) {
  const parts = type.split("/");
  const full = parts.length === 2 ? `${parts[0]}/msg/${parts[1]}` : type;
  for (const dir of msgDirs) {
    const file = path.join(dir, `${full}.msg`);
    if (fs.existsSync(file)) return fs.readFileSync(file, "utf8");
  }
  return null;
}

// The ROS 2 concatenated definition of `type` from .msg files: the type's text, then each type
// it uses after a line of 80 '=' and "MSG: pkg/Type".
function definitionFromMsgFiles(msgDirs, type) {
  const root = msgText(msgDirs, type);
  if (root === null) return null;
  const seen = new Set([type]);
  const queue = [[type, root]];
  let text = root;
  while (queue.length > 0) {
    const [current, body] = queue.shift();
    const pkg = current.split("/")[0];
    for (const field of parse(body, { ros2: true, skipTypeFixup: true })[0].definitions) {
      if (!field.isComplex) continue;
      const p = field.type.split("/");
      const dep = p.length === 1 ? `${pkg}/msg/${p[0]}` : p.length === 2 ? `${p[0]}/msg/${p[1]}` : field.type;
      if (seen.has(dep)) continue;
      seen.add(dep);
      const depText = msgText(msgDirs, dep);
      if (depText === null) throw new Error(`no .msg file for ${dep} (used by ${current})`);
      const [depPkg, , depName] = dep.split("/");
      text += `\n${SEPARATOR}\nMSG: ${depPkg}/${depName}\n${depText}`;
      queue.push([dep, depText]);
    }
  }
  return text;
}

function embeddedDefinitions(SQL, bytes) {
  const db = new SQL.Database(bytes);
  try {
    const table = db.exec("SELECT 1 FROM sqlite_master WHERE type='table' AND name='message_definitions'");
    if (table.length === 0) return new Map();
    const rows = db.exec("SELECT topic_type, encoding, encoded_message_definition FROM message_definitions ORDER BY id")[0];
    const defs = new Map();
    for (const [type, encoding, text] of rows ? rows.values : []) {
      if (!defs.has(type)) defs.set(type, { encoding, text });
    }
    return defs;
  } finally {
    db.close();
  }
}

function toJson(value) {
  if (typeof value === "bigint") return value.toString();
  if (typeof value === "number") {
    if (Number.isNaN(value)) return "NaN";
    if (!Number.isFinite(value)) return value > 0 ? "Infinity" : "-Infinity";
    return value;
  }
  if (ArrayBuffer.isView(value)) return Array.from(value, toJson);
  if (Array.isArray(value)) return value.map(toJson);
  if (value !== null && typeof value === "object") {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = toJson(v);
    return out;
  }
  return value;
}

function nanoseconds(time) {
  return (BigInt(time.sec) * 1000000000n + BigInt(time.nsec)).toString();
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  // The wasm binary is handed over: sql.js would otherwise fetch() it, which Node cannot do
  // for a file path.
  const wasm = fs.readFileSync(require.resolve("@foxglove/sql.js/dist/sql-wasm.wasm"));
  const SQL = await SqliteSqljs.Initialize({ wasmBinary: wasm });
  const out = { bag: args.bag, files: [], message_count: 0, start_ns: null, end_ns: null, topics: [], messages: [] };
  const topicIndex = new Map();
  const readers = new Map();  // type → MessageReader | Error
  let failures = 0;
  let start = null;
  let end = null;

  for (const file of databaseFiles(args.bag)) {
    out.files.push(path.basename(file));
    let bytes;
    let db;
    try {
      bytes = new Uint8Array(fs.readFileSync(file));
      db = new SqliteSqljs(bytes);
      await db.open();
    } catch (e) {
      usage(`${file}: cannot open: ${e.message}`);
    }
    const embedded = embeddedDefinitions(SQL, bytes);
    const counts = await db.messageCounts();
    for (const topic of await db.readTopics()) {
      if (!topicIndex.has(topic.name)) {
        topicIndex.set(topic.name, out.topics.length);
        out.topics.push({
          name: topic.name,
          type: topic.type,
          serialization_format: topic.serializationFormat,
          count: 0,
          offered_qos_profiles: topic.offeredQosProfiles.length,
          definition: null,
        });
      }
      const entry = out.topics[topicIndex.get(topic.name)];
      entry.count += Number(counts.get(topic.name) ?? 0);
      if (readers.has(topic.type)) {
        if (!(readers.get(topic.type) instanceof Error)) entry.definition = readers.get(topic.type).source;
        continue;
      }
      try {
        const def = embedded.get(topic.type);
        let text = null;
        let source = null;
        if (def !== undefined && def.encoding === "ros2msg" && def.text !== "") {
          text = def.text;
          source = "embedded";
        } else {
          text = definitionFromMsgFiles(args.msgDirs, topic.type);
          source = text === null ? null : "msg";
        }
        if (text === null) {
          throw new Error(def !== undefined ? `embedded definition has encoding '${def.encoding}'`
                                            : "no embedded definition and no .msg file (--msg)");
        }
        const reader = new MessageReader(parse(text, { ros2: true }));
        reader.source = source;
        readers.set(topic.type, reader);
        entry.definition = source;
      } catch (e) {
        readers.set(topic.type, new Error(`${topic.type}: ${e.message}`));
      }
    }
    const [first, last] = await db.timeRange();
    for await (const m of db.readMessages()) {
      const timestamp = nanoseconds(m.timestamp);
      const row = { topic: m.topic.name, timestamp_ns: timestamp, size: m.data.byteLength, data: null };
      const reader = readers.get(m.topic.type);
      if (m.topic.serializationFormat !== "cdr") {
        row.error = `serialization format '${m.topic.serializationFormat}' is not cdr`;
      } else if (reader instanceof Error) {
        row.error = reader.message;
      } else {
        try {
          row.data = toJson(reader.readMessage(m.data));
          row.trailing_bytes = m.data.byteLength - reader.lastReadByteLength();
        } catch (e) {
          row.error = `cannot decode as ${m.topic.type}: ${e.message}`;
        }
      }
      if (row.error !== undefined) ++failures;
      out.messages.push(row);
      ++out.message_count;
    }
    await db.close();
    if (out.message_count > 0) {
      const f = BigInt(nanoseconds(first));
      const l = BigInt(nanoseconds(last));
      start = start === null || f < start ? f : start;
      end = end === null || l > end ? l : end;
    }
  }
  out.start_ns = start === null ? null : start.toString();
  out.end_ns = end === null ? null : end.toString();
  process.stdout.write(`${JSON.stringify(out, null, 1)}\n`);
  process.exit(failures === 0 ? 0 : 1);
}

main().catch((e) => {
  process.stderr.write(`read_bag: ${e.stack || e}\n`);
  process.exit(2);
});
