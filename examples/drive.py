#!/usr/bin/env python3
"""Drives a world from Python through ctypes, no compiled binding: its
events as vrml_world_on_event gives them, an event sent in, a field read.

usage: drive.py WORLD [LIBVRML]   (LIBVRML: the library's path; default
libvrml.so.0 from the usual places)"""
import ctypes, sys

lib = ctypes.CDLL(sys.argv[2] if len(sys.argv) > 2 else "libvrml.so.0")
lib.vrml_version.restype = ctypes.c_char_p
lib.vrml_world_open.restype = ctypes.c_void_p
lib.vrml_world_open.argtypes = [ctypes.c_char_p, ctypes.POINTER(ctypes.c_void_p)]
lib.vrml_world_close.argtypes = [ctypes.c_void_p]
lib.vrml_world_advance.argtypes = [ctypes.c_void_p, ctypes.c_double]
lib.vrml_world_send.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.POINTER(ctypes.c_void_p)]
lib.vrml_world_get.restype = ctypes.c_void_p
lib.vrml_world_get.argtypes = [ctypes.c_void_p, ctypes.c_char_p]
lib.vrml_free.argtypes = [ctypes.c_void_p]
EVENT = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p)
lib.vrml_world_on_event.argtypes = [ctypes.c_void_p, EVENT, ctypes.c_void_p]

def text(pointer):
    """A string the library malloc'd, copied, then freed."""
    if not pointer:
        return None
    s = ctypes.string_at(pointer).decode()
    lib.vrml_free(pointer)
    return s

print("libvrml", lib.vrml_version().decode())
error = ctypes.c_void_p()
world = lib.vrml_world_open(sys.argv[1].encode(), ctypes.byref(error))
if not world:
    sys.exit(text(error.value))
events = []
on_event = EVENT(lambda user, line: events.append(line.decode()))
lib.vrml_world_on_event(world, on_event, None)
for k in range(11):
    lib.vrml_world_advance(world, k * 0.1)
print("%d events in the first second; the first: %s" % (len(events), events[0] if events else None))
if lib.vrml_world_send(world, b"NoSuchNode.translation", b"1 2 3", ctypes.byref(error)) != 0:
    print("refused, as it should be:", text(error.value))
lib.vrml_world_close(world)
