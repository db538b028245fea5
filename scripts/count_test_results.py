#!/usr/bin/env python3
"""Counts the test cases in catkin's JUnit results once each and prints 'N passed, N failed'.

catkin_test_results double-counts gtest cases and passes when there are no results at all, so the
counting is done here (docs/building-and-testing.md, "Debian 12 and its ROS packages"):
  gtest-*.xml     a gtest binary: its <testcase> elements
  rosunit-*.xml   the real cases of a rostest
  rostest-*.xml   the rostest wrapper: counts only when it failed (launch error, time-out)
  MISSING-*.xml   a test that produced nothing: one failure
Exits 1 when a case failed or none ran.
"""
import os
import sys
import xml.etree.ElementTree as ET


def cases(path):
    root = ET.parse(path).getroot()
    for case in root.iter("testcase"):
        name = "%s.%s" % (case.get("classname", ""), case.get("name", ""))
        failed = case.find("failure") is not None or case.find("error") is not None
        skipped = case.find("skipped") is not None or case.get("status") == "notrun"
        yield name, failed, skipped


def main():
    results_dir = sys.argv[1]
    passed, failed, skipped, failures = 0, 0, 0, []
    for dirpath, _, files in os.walk(results_dir):
        for f in sorted(files):
            if not f.endswith(".xml"):
                continue
            path = os.path.join(dirpath, f)
            try:
                if f.startswith("MISSING-"):
                    failed += 1
                    failures.append(f + " (the test produced no results)")
                    continue
                entries = list(cases(path))
            except ET.ParseError as error:
                failed += 1
                failures.append("%s (unreadable: %s)" % (f, error))
                continue
            if f.startswith("rostest-"):
                # The wrapper repeats the rosunit cases; only its own failure counts.
                for name, bad, _ in entries:
                    if bad:
                        failed += 1
                        failures.append("%s: %s" % (f, name))
                continue
            for name, bad, skip in entries:
                if skip:
                    skipped += 1
                elif bad:
                    failed += 1
                    failures.append("%s: %s" % (f, name))
                else:
                    passed += 1
    for line in failures:
        print("FAILED " + line)
    summary = "%d passed, %d failed" % (passed, failed)
    if skipped:
        summary += ", %d skipped" % skipped
    print(summary)
    if passed + failed == 0:
        print("no test ran", file=sys.stderr)
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
