#!/usr/bin/env node
// Checks the ROS 2 message definitions built into mocam (common/ros2, dumped by
// ros2_definitions_dump) with Foxglove's parser, as a bag reader or live view would use them:
// every concatenated definition is in rosbag2's ros2msg form (the type's .msg, then for each type
// it uses a line of 80 '=', "MSG: pkg/Type" and that .msg), @foxglove/rosmsg parses it, and
// with the parsed definitions @foxglove/rosmsg2-serialization writes every fixture of the type to
// the fixture's bytes and reads the fixture's bytes back to its values.
//
//   node tests/ros2/check_definitions.js --msg ros2 --definitions DUMP --fixtures FIXTURES
//
// Exit status: 0 all checked; 1 a check failed (the message says which); 2 bad usage.
"use strict";

const fs = require("fs");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");
const { fail, msgText, mapValue, differences, writeMessage, hexLines } = require("./generate_fixtures.js");

const SEPARATOR = "=".repeat(80);

function parseArgs(argv) {
  const args = {};
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i];
    if (!["--msg", "--definitions", "--fixtures"].includes(key) || i + 1 >= argv.length) break;
    args[key.slice(2)] = argv[i + 1];
  }
  if (!args.msg || !args.definitions || !args.fixtures) {
    process.stderr.write("usage: check_definitions.js --msg DIR --definitions FILE --fixtures FILE\n");
    process.exit(2);
  }
  return args;
}

function readJson(file) {
  try {
    return JSON.parse(fs.readFileSync(file, "utf8"));
  } catch (e) {
    return fail(`${file}: ${e.message}`);
  }
}

// The parts of a ros2msg concatenation: [{type, text}], the root first (type null).
function splitConcatenation(type, text) {
  const parts = [];
  const delimiter = `\n${SEPARATOR}\nMSG: `;
  let rest = text;
  let name = null;
  for (;;) {
    const at = rest.indexOf(delimiter);
    parts.push({ type: name, text: at < 0 ? rest : rest.slice(0, at) });
    if (at < 0) return parts;
    rest = rest.slice(at + delimiter.length);
    const eol = rest.indexOf("\n");
    if (eol < 0) fail(`${type}: a "MSG: " line without its definition`);
    name = rest.slice(0, eol);
    rest = rest.slice(eol + 1);
  }
}

// Fixture values back to what the serialiser takes: doubles from text, 64-bit integers BigInt.
function fromFixtureValue(defs, value) {
  return mapValue(defs, defs[0].definitions, value, (type, v) => {
    if (type === "float64") return Number(v);  // "-0", "NaN", "Infinity" and "5e-324" exactly
    if (type === "int64" || type === "uint64") return BigInt(v);
    return v;
  }, "");
}

function main() {
  const args = parseArgs(process.argv.slice(2));
  const dump = readJson(args.definitions);
  const fixtures = readJson(args.fixtures).fixtures ?? [];
  let definitions = 0;
  let checked = 0;
  for (const [type, { definition }] of Object.entries(dump)) {
    // The form: the root's file unchanged, then each dependency once, each its file unchanged.
    const parts = splitConcatenation(type, definition);
    if (parts[0].text !== msgText(args.msg, type)) fail(`${type}: does not begin with its .msg file`);
    const seen = new Set([type]);
    for (const { type: dep, text } of parts.slice(1)) {
      // rosbag2's writer names a dependency "pkg/Type", as .msg files spell it.
      if (!/^[a-z][a-z0-9_]*\/[A-Z][A-Za-z0-9]*$/.test(dep)) fail(`${type}: "MSG: ${dep}" is not pkg/Type`);
      const full = dep.replace("/", "/msg/");
      if (seen.has(full)) fail(`${type}: ${dep} appears twice`);
      seen.add(full);
      if (text !== msgText(args.msg, full)) fail(`${type}: the text after "MSG: ${dep}" is not its .msg file`);
    }
    let defs;
    try {
      defs = parse(definition, { ros2: true });
    } catch (e) {
      fail(`${type}: @foxglove/rosmsg cannot parse the definition: ${e.message}`);
    }
    const raw = { ros2: true, skipTypeFixup: true };  // a lone .msg cannot resolve its types
    const own = parse(msgText(args.msg, type), raw)[0].definitions;
    if (JSON.stringify(parse(definition, raw)[0].definitions) !== JSON.stringify(own)) {
      fail(`${type}: the parsed root differs from its .msg file`);
    }
    // Every complex field resolves among the parsed definitions (a missing dependency fails).
    for (const d of defs) {
      for (const f of d.definitions) {
        if (f.isComplex === true && !defs.some((e) => e.name === f.type)) {
          fail(`${type}: ${d.name ?? type}.${f.name} of type ${f.type} has no definition`);
        }
      }
    }
    ++definitions;
    const writer = new MessageWriter(defs);
    const reader = new MessageReader(defs);
    for (const f of fixtures.filter((x) => x.type === type)) {
      const value = fromFixtureValue(defs, f.value);
      const bytes = writeMessage(writer, value);
      if (JSON.stringify(hexLines(bytes)) !== JSON.stringify(f.cdr)) {
        fail(`${type} ${f.name}: written with the embedded definition, the bytes differ from the fixture's`);
      }
      const diff = differences(defs, value, reader.readMessage(Buffer.from(f.cdr.join(""), "hex")));
      if (diff.length > 0) fail(`${type} ${f.name}: read with the embedded definition:\n  ${diff.join("\n  ")}`);
      ++checked;
    }
  }
  if (definitions === 0 || checked === 0) fail(`nothing checked (${definitions} definitions, ${checked} fixtures)`);
  process.stdout.write(`check_definitions: ${definitions} definitions parsed, ${checked} fixtures written and read with them\n`);
}

main();
