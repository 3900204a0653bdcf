#!/usr/bin/env python3
"""The HTTP server of the network tests (issue 11): the files of a folder,
plus the misbehaving answers the loader must survive. It listens on a free
port of 127.0.0.1, writes the port to PORT_FILE, and logs each request
("METHOD PATH STATUS") to LOG_FILE, so that tests can count downloads.

usage: serve.py ROOT PORT_FILE LOG_FILE

  /redirect/N/...  302 to /redirect/N-1/..., and /redirect/0/PATH to /PATH
  /loop            302 to itself
  /to-file         302 to file:///etc/hostname
  /slow/...        waits 30 s before answering
  /endless         200 with bytes that never end
  /fresh/PATH      PATH, with Cache-Control: max-age=3600
  /check/PATH      PATH, with Cache-Control: no-cache and an ETag
                   (If-None-Match answered 304)
  /gzip/PATH       PATH gzip'd, with Content-Encoding: gzip
  /notvrml         200 with an HTML page
"""
import gzip
import hashlib
import http.server
import os
import sys
import time

ROOT, PORT_FILE, LOG_FILE = sys.argv[1:4]


class Handler(http.server.BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"

    def log_message(self, fmt, *args):
        pass

    def log(self, status):
        with open(LOG_FILE, "a") as f:
            f.write("%s %s %d\n" % (self.command, self.path, status))

    def answer(self, status, body=b"", headers=()):
        self.log(status)
        self.send_response(status)
        for k, v in headers:
            self.send_header(k, v)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def redirect(self, where):
        self.answer(302, b"", [("Location", where)])

    def do_GET(self):
        p = self.path.split("?")[0]
        if p.startswith("/redirect/"):
            rest = p[len("/redirect/"):]
            n, _, tail = rest.partition("/")
            if int(n) == 0:
                return self.redirect("/" + tail)
            return self.redirect("/redirect/%d/%s" % (int(n) - 1, tail))
        if p == "/loop":
            return self.redirect("/loop")
        if p == "/to-file":
            return self.redirect("file:///etc/hostname")
        if p.startswith("/slow/"):
            self.log(0)
            time.sleep(30)
            return
        if p == "/endless":
            self.log(200)
            self.send_response(200)
            self.send_header("Content-Type", "model/vrml")
            self.end_headers()
            chunk = b"#VRML V2.0 utf8\n" + b"Group {}\n" * 8192
            try:
                while True:
                    self.wfile.write(chunk)
            except (BrokenPipeError, ConnectionResetError):
                return
        if p == "/notvrml":
            return self.answer(200, b"<html><body>Not here</body></html>\n", [("Content-Type", "text/html")])
        headers = []
        if p.startswith("/fresh/"):
            p = p[len("/fresh"):]
            headers.append(("Cache-Control", "max-age=3600"))
        check = p.startswith("/check/")
        gz = p.startswith("/gzip/")
        if check:
            p = p[len("/check"):]
        if gz:
            p = p[len("/gzip"):]
        path = os.path.join(ROOT, p.lstrip("/"))
        if ".." in p.split("/") or not os.path.isfile(path):
            return self.answer(404, b"not found\n", [("Content-Type", "text/plain")])
        with open(path, "rb") as f:
            body = f.read()
        if check:
            etag = '"%s"' % hashlib.sha256(body).hexdigest()[:16]
            headers += [("Cache-Control", "no-cache"), ("ETag", etag)]
            if self.headers.get("If-None-Match") == etag:
                self.log(304)
                self.send_response(304)
                for k, v in headers:
                    self.send_header(k, v)
                self.send_header("Content-Length", "0")
                self.end_headers()
                return
        if gz:
            body = gzip.compress(body)
            headers.append(("Content-Encoding", "gzip"))
        self.answer(200, body, headers)


server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
server.daemon_threads = True
with open(PORT_FILE + ".tmp", "w") as f:
    f.write(str(server.server_address[1]))
os.rename(PORT_FILE + ".tmp", PORT_FILE)
server.serve_forever()
