// A multipart/x-mixed-replace reader for the station's MJPEG stream: bytes in as they arrive,
// one callback per whole part with its body and the headers the station sets. Every length is
// checked: a header block above MAX_HEADER or a Content-Length above MAX_BODY (or missing) is
// malformed, and push() returns false. Pure: tested in node (web/tests/units.test.mjs).
const MAX_HEADER = 8192;
const MAX_BODY = 4 << 20;
const decoder = new TextDecoder();

function indexOfBlankLine(bytes, from, to) {
  for (let i = from; i + 3 < to; i++) {
    if (bytes[i] === 13 && bytes[i + 1] === 10 && bytes[i + 2] === 13 && bytes[i + 3] === 10) return i;
  }
  return -1;
}

export function parseMultipart(onPart) {
  let buffer = new Uint8Array(64 * 1024);
  let start = 0, end = 0;
  const append = (chunk) => {
    if (end + chunk.length > buffer.length) {
      const kept = end - start;
      const grown = new Uint8Array(Math.max(buffer.length, 2 * (kept + chunk.length)));
      grown.set(buffer.subarray(start, end));
      buffer = grown;
      start = 0;
      end = kept;
    }
    buffer.set(chunk, end);
    end += chunk.length;
  };
  return {
    push(chunk) {
      append(chunk);
      for (;;) {
        const blank = indexOfBlankLine(buffer, start, end);
        if (blank < 0) return end - start <= MAX_HEADER;
        if (blank - start > MAX_HEADER) return false;
        const headers = {};
        for (const line of decoder.decode(buffer.subarray(start, blank)).split('\r\n')) {
          const colon = line.indexOf(':');
          if (colon > 0) headers[line.slice(0, colon).trim().toLowerCase()] = line.slice(colon + 1).trim();
        }
        const length = Number(headers['content-length']);
        if (!Number.isInteger(length) || length < 0 || length > MAX_BODY) return false;
        const bodyStart = blank + 4;
        if (end - bodyStart < length + 2) return true;  // the rest of the body is still coming
        onPart({
          body: buffer.slice(bodyStart, bodyStart + length),
          frameId: Number(headers['x-frame-id']) || 0,
          captureUs: Number(headers['x-capture-us']) || 0,
        });
        start = bodyStart + length + 2;  // and the CRLF before the next boundary
        if (start === end) start = end = 0;
      }
    },
  };
}
