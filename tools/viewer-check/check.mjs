// Read p3at-mj MCAP logs with the TypeScript libraries the Foxglove app and Lichtblick load
// MCAP with (@mcap/core, @mcap/support's zstd and protobuf descriptors, protobufjs), and decode
// every message: a check of the logs by readers the recorder did not write.
//
//   cd tools/viewer-check && npm ci && node check.mjs LOG.mcap [LOG2.mcap ...]
//
// Per file: the summary and index are read (McapIndexedReader), every message is read through
// the index with CRC checks and decoded by its channel's schema (protobuf: the FileDescriptorSet
// in the schema record, as the viewers build their decoders; JSON: JSON.parse, and every field
// of the message is declared in the JSON schema's properties), the per-channel counts equal the
// summary's statistics, and the whole file streams with CRC checks (McapStreamReader). Prints
// one line per channel and exits 1 on the first failure.
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers, protobufFromBinaryDescriptor } from "@mcap/support";
import { open, readFile, stat } from "node:fs/promises";

function fail(file, why) {
  console.error(`${file}: FAIL: ${why}`);
  process.exit(1);
}

function fileReadable(handle, size) {
  return {
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      await handle.read(buffer, 0, Number(length), Number(offset));
      return buffer;
    },
  };
}

function undeclared(value, schema, path) {
  // fields written that the JSON schema does not declare (the viewers' Plot path completion and
  // message-path parser work from the declared properties)
  if (schema === undefined || value === null || typeof value !== "object") return [];
  if (Array.isArray(value)) {
    return value.flatMap((v, i) => undeclared(v, schema.items, `${path}[${i}]`));
  }
  const props = schema.properties ?? {};
  return Object.entries(value).flatMap(([k, v]) =>
    k in props ? undeclared(v, props[k], `${path}.${k}`) : [`${path}.${k}`],
  );
}

async function check(file, decompressHandlers) {
  const { size } = await stat(file);
  const handle = await open(file);
  const reader = await McapIndexedReader.Initialize({
    readable: fileReadable(handle, size),
    decompressHandlers,
  });
  const decoders = new Map();
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema) fail(file, `channel ${channel.topic} has no schema`);
    if (channel.messageEncoding === "protobuf" && schema.encoding === "protobuf") {
      const type = protobufFromBinaryDescriptor(schema.data).lookupType(schema.name);
      decoders.set(id, (data) => type.toObject(type.decode(data), { defaults: true }));
    } else if (channel.messageEncoding === "json" && schema.encoding === "jsonschema") {
      const jsonSchema = JSON.parse(new TextDecoder().decode(schema.data));
      decoders.set(id, (data) => {
        const message = JSON.parse(new TextDecoder().decode(data));
        const extra = undeclared(message, jsonSchema, channel.topic);
        if (extra.length) fail(file, `${extra[0]} is written but not in the JSON schema`);
        return message;
      });
    } else {
      fail(file, `${channel.topic}: unexpected encodings ${channel.messageEncoding}/${schema.encoding}`);
    }
  }
  const counts = new Map();
  for await (const message of reader.readMessages({ validateCrcs: true })) {
    decoders.get(message.channelId)(message.data);
    counts.set(message.channelId, (counts.get(message.channelId) ?? 0) + 1);
  }
  const expected = reader.statistics?.channelMessageCounts ?? new Map();
  for (const [id, channel] of reader.channelsById) {
    const n = counts.get(id) ?? 0;
    if (BigInt(n) !== (expected.get(id) ?? 0n)) {
      fail(file, `${channel.topic}: ${n} messages read, the statistics say ${expected.get(id)}`);
    }
    if (n === 0) fail(file, `${channel.topic}: an empty channel`);
    const schema = reader.schemasById.get(channel.schemaId);
    console.log(`${file}: ${channel.topic} ${schema.name} ${n} messages decoded`);
  }
  await handle.close();
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(await readFile(file));
  let records = 0;
  for (let record; (record = stream.nextRecord()); ) records += 1;
  if (!stream.done()) fail(file, "the stream did not reach the footer");
  console.log(`${file}: ok (${records} records streamed with CRC checks)`);
}

const files = process.argv.slice(2);
if (!files.length) {
  console.error("usage: node check.mjs LOG.mcap [LOG2.mcap ...]");
  process.exit(2);
}
const decompressHandlers = await loadDecompressHandlers();
for (const file of files) {
  try {
    await check(file, decompressHandlers);
  } catch (error) {
    fail(file, error instanceof Error ? error.message : String(error));
  }
}
