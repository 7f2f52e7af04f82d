#!/usr/bin/env python3
"""Serves a folder on 127.0.0.1 for scripts/serve.sh, as `python3 -m http.server` does, except that
a file with an up-to-date precompressed copy beside it (NAME.br or NAME.gz, which
scripts/build_web.sh writes for the wasm and its JS) is sent compressed to a browser that accepts
that encoding (Content-Encoding, Vary: Accept-Encoding): the wasm download is then about a third
of its size. With --prefix /rotorlab/ the folder is served under that path only, as a static host
serves a project page (https://USER.github.io/rotorlab/). Prints "serving on PORT" once it
listens (PORT 0 picks a free one)."""

import argparse
import functools
import http.server
import os
import sys


class Handler(http.server.SimpleHTTPRequestHandler):
    prefix = "/"
    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".wasm": "application/wasm",
        ".js": "text/javascript",
    }

    def accepted(self):
        """The encodings the request accepts (q=0 means refused)."""
        out = set()
        for part in self.headers.get("Accept-Encoding", "").split(","):
            name, _, params = part.strip().partition(";")
            if name and params.replace(" ", "") not in ("q=0", "q=0.0"):
                out.add(name.lower())
        return out

    def redirect(self, location):
        self.send_response(301)
        self.send_header("Location", location)
        self.end_headers()

    def send_head(self):
        route, mark, query = self.path.partition("?")
        if not route.startswith(self.prefix):
            if route + "/" == self.prefix:
                # The project page's address without its slash: where a static host sends it.
                self.redirect(self.prefix + mark + query)
                return None
            self.send_error(404, "outside the served prefix")
            return None
        inner = "/" + route[len(self.prefix):]
        path = self.translate_path(inner)
        if os.path.isdir(path) and not inner.endswith("/"):
            # A folder without its slash, sent to it under the prefix (the standard redirect
            # would drop the prefix).
            self.redirect(route + "/" + mark + query)
            return None
        self.path = inner + mark + query
        if os.path.isfile(path):
            accepted = self.accepted()
            for encoding, suffix in (("br", ".br"), ("gzip", ".gz")):
                packed = path + suffix
                # A copy older than its file is stale (a later dev build): never send it.
                # Whole seconds: the compressors copy the file's time at that resolution.
                if (encoding in accepted and os.path.isfile(packed)
                        and int(os.path.getmtime(packed)) >= int(os.path.getmtime(path))):
                    f = open(packed, "rb")
                    self.send_response(200)
                    self.send_header("Content-Type", self.guess_type(path))
                    self.send_header("Content-Encoding", encoding)
                    self.send_header("Content-Length", str(os.fstat(f.fileno()).st_size))
                    self.send_header("Vary", "Accept-Encoding")
                    self.send_header("Cache-Control", "no-cache")
                    self.end_headers()
                    return f
        return super().send_head()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--port", type=int, default=8080)
    parser.add_argument("--directory", default="www")
    parser.add_argument("--prefix", default="/", help="URL path the folder is served under")
    args = parser.parse_args()
    prefix = "/" + args.prefix.strip("/") + "/" if args.prefix.strip("/") else "/"
    handler = functools.partial(type("PrefixHandler", (Handler,), {"prefix": prefix}),
                                directory=args.directory)
    server = http.server.ThreadingHTTPServer(("127.0.0.1", args.port), handler)
    print(f"serving on {server.server_address[1]}", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        sys.exit(0)


if __name__ == "__main__":
    main()
