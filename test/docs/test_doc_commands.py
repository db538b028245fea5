#!/usr/bin/env python3
"""rostest: every `rosrun deck_landing ...` and `roslaunch deck_landing ...` line of README.md and
docs/*.md works as a newcomer would type it: exit status 0 and not one warning in its output.

How each kind of command is run, briefly:
  rosrun deck_landing campaign ...   with --list appended: every argument is parsed and checked, the
                                     trials' commands are printed, none is run
  other rosrun lines                 as written, in a fresh folder (they finish in seconds)
  roslaunch lines                    as written, with a master of their own on a free port and a
                                     virtual display (rviz), until every node of the launch has
                                     registered and every nodelet is loaded in its manager; then
                                     stopped with SIGINT, as a user's Ctrl-C, which must end it
                                     cleanly
A command that does not come up within DEADLINE_S fails, naming what it was still waiting for.
"""
import glob
import os
import re
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import unittest

import rosgraph
import roslaunch.config
import roslaunch.rlutil
import rostest

PKG_DIR = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", ".."))
DEADLINE_S = 120.0  # a failure deadline for a command to come up or to end, not a measure

# Output that counts as a warning: rosconsole's and rospy's levels above INFO, Python's and the
# shell's warnings, tracebacks, find's complaints (rosrun's search) and roslaunch's dead processes.
WARNING = re.compile(r"\[ ?(WARN|ERROR|FATAL) ?\]|\bwarning\b|Traceback|^find: |has died|"
                     r"non-unique|Couldn't find", re.IGNORECASE | re.MULTILINE)
RVIZ_DIED = re.compile(r"\[rviz[-\w]*\] process has died")
COMMAND_LINE = re.compile(r"^\s*(?:\$ )?((?:rosrun|roslaunch) deck_landing\s.*)$")
INLINE_COMMAND = re.compile(r"`((?:rosrun|roslaunch) deck_landing\s[^`]*)`")


def documents():
    return [os.path.join(PKG_DIR, "README.md")] + sorted(
        glob.glob(os.path.join(PKG_DIR, "docs", "*.md")))


def shell_part(text):
    """The command without a trailing comment and without what it is piped into (another tool)."""
    quote, depth = None, 0
    for i, ch in enumerate(text):
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        elif depth == 0 and (ch == "|" or (ch == "#" and (i == 0 or text[i - 1].isspace()))):
            return text[:i].strip()
    return text.strip()


def documented_commands():
    """[(command, "file:line")] in the order of the documents, each command once."""
    found = {}
    for path in documents():
        in_block = False
        with open(path) as f:
            for number, line in enumerate(f, 1):
                if line.lstrip().startswith("```"):
                    in_block = not in_block
                    continue
                match = COMMAND_LINE.match(line) if in_block else None
                texts = [match.group(1)] if match else \
                    [] if in_block else [m.group(1) for m in INLINE_COMMAND.finditer(line)]
                for text in texts:
                    found.setdefault(shell_part(text),
                                     "%s:%d" % (os.path.relpath(path, PKG_DIR), number))
    return list(found.items())


def read(path):
    with open(path) as f:
        return f.read()


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def expand(command):
    """The words of `command` as bash expands them ($(rospack find ...) and the like)."""
    out = subprocess.run(["bash", "-c", 'set -- %s; printf "%%s\\0" "$@"' % command],
                         capture_output=True, text=True, check=True).stdout
    return out.split("\0")[:-1]


def launch_nodes(words):
    """{node name: manager} of the launch `roslaunch deck_landing FILE ARGS...` starts; the manager
    is that of a `nodelet load` node, None for any other node."""
    launch_file = roslaunch.rlutil.resolve_launch_arguments(words[1:3])[0]
    config = roslaunch.config.load_config_default([(launch_file, words[3:])], None, verbose=False)
    nodes = {}
    for node in config.nodes:
        name = rosgraph.names.ns_join(node.namespace, node.name)
        args = node.args.split()
        loads = node.package == "nodelet" and node.type == "nodelet" and args[:1] == ["load"]
        nodes[name] = rosgraph.names.ns_join(node.namespace, args[2]) if loads else None
    return nodes


def loaded_nodelets(manager, env):
    result = subprocess.run(["rosservice", "call", manager + "/list"], env=env,
                            capture_output=True, text=True)
    return set(re.findall(r"(/[\w/]+)", result.stdout)) if result.returncode == 0 else set()


def waiting_for(master, nodes, env):
    """What of the launch is not up yet (empty when all of it is)."""
    try:
        state = master.getSystemState()
    except (OSError, rosgraph.MasterException):
        return ["the master"]
    registered = {n for kind in state for _, names in kind for n in names}
    missing = [n for n in nodes if n not in registered]
    if missing:
        return missing
    waiting = []
    for manager in sorted({m for m in nodes.values() if m}):
        loaded = loaded_nodelets(manager, env)
        waiting += ["nodelet %s in %s" % (n, manager) for n, m in nodes.items()
                    if m == manager and n not in loaded]
    return waiting


class DocCommands(unittest.TestCase):
    """One test case per documented command (added below the class), named by its place."""
    display = None

    @classmethod
    def setUpClass(cls):
        cls.work = tempfile.mkdtemp(prefix="doc_commands_")
        cls.env = dict(os.environ, ROS_HOME=os.path.join(cls.work, "ros_home"))
        # A display, as a newcomer at a desktop has: the launch files that start rviz when
        # DISPLAY is set (sim_landing.launch, split_landing.launch) start it here too.
        # -displayfd: Xvfb takes a free display number and writes it once it accepts clients.
        cls.display = subprocess.Popen(["Xvfb", "-displayfd", "1", "-screen", "0", "1280x800x24",
                                        "-nolisten", "tcp"], stdout=subprocess.PIPE,
                                       stderr=subprocess.DEVNULL, text=True)
        cls.env["DISPLAY"] = ":" + cls.display.stdout.readline().strip()

    @classmethod
    def tearDownClass(cls):
        if cls.display:
            cls.display.terminate()
            cls.display.wait()
        shutil.rmtree(cls.work, ignore_errors=True)  # a failure's message carries its output

    def test_the_documents_have_commands(self):
        # The extraction itself can fail: the docs have roslaunch and rosrun lines.
        self.assertTrue(any(c.startswith("roslaunch") for c, _ in COMMANDS), COMMANDS)
        self.assertTrue(any(c.startswith("rosrun") for c, _ in COMMANDS), COMMANDS)

    def check(self, command, where):
        output = self.run_launch(command) if command.startswith("roslaunch") \
            else self.run_rosrun(command)
        warnings = [line for line in output.splitlines() if WARNING.search(line)]
        self.assertEqual(warnings, [], "%s: `%s` printed warnings:\n%s" % (
            where, command, "\n".join(warnings[:20])))

    def folder(self):
        return tempfile.mkdtemp(dir=self.work)

    def run_rosrun(self, command):
        if command.split()[2] == "campaign":
            command += " --list"
        result = subprocess.run(["bash", "-c", command], cwd=self.folder(), env=self.env,
                                capture_output=True, text=True, timeout=DEADLINE_S)
        output = result.stdout + result.stderr
        self.assertEqual(result.returncode, 0, "`%s` exited with %d:\n%s" % (
            command, result.returncode, output[-3000:]))
        return output

    def run_launch(self, command):
        port = free_port()
        env = dict(self.env, ROS_MASTER_URI="http://127.0.0.1:%d" % port)
        words = expand(command)
        nodes = launch_nodes(words)
        log_path = os.path.join(self.folder(), "launch.log")
        with open(log_path, "w") as log:
            launch = subprocess.Popen([words[0], "-p", str(port)] + words[1:], cwd=self.work,
                                      env=env, stdout=log, stderr=subprocess.STDOUT,
                                      start_new_session=True)
        try:
            master = rosgraph.Master("/doc_commands", master_uri=env["ROS_MASTER_URI"])
            deadline = time.monotonic() + DEADLINE_S
            waiting = ["the master"]
            while waiting and launch.poll() is None and time.monotonic() < deadline:
                time.sleep(0.2)
                waiting = waiting_for(master, nodes, env)
            self.assertIsNone(launch.poll(), "`%s` ended before it was up:\n%s" % (
                command, read(log_path)[-3000:]))
            self.assertEqual(waiting, [], "`%s` still waiting for %s after %.0f s:\n%s" % (
                command, ", ".join(waiting), DEADLINE_S, read(log_path)[-3000:]))
            launch.send_signal(signal.SIGINT)
            status = launch.wait(timeout=DEADLINE_S)
        finally:
            if launch.poll() is None:
                os.killpg(launch.pid, signal.SIGKILL)
                launch.wait()
        output = read(log_path)
        self.assertEqual(status, 0, "`%s` exited with %d on SIGINT:\n%s" % (
            command, status, output[-3000:]))
        # rviz under Xvfb's software OpenGL sometimes dies (a segfault or an abort, at start-up or
        # while it shuts down; seen in two of five runs here): not the package's code, and not what
        # a user sees at a desktop. rviz is still started and must register like every node; its
        # death is not counted as the command's warning.
        return "\n".join(line for line in output.splitlines()
                          if not RVIZ_DIED.search(line))


COMMANDS = documented_commands()
for index, (doc_command, doc_place) in enumerate(COMMANDS):
    slug = re.sub(r"\W+", "_", doc_place)
    setattr(DocCommands, "test_%02d_%s" % (index, slug),
            lambda self, c=doc_command, w=doc_place: self.check(c, w))

if __name__ == "__main__":
    rostest.rosrun("deck_landing", "doc_commands", DocCommands)
