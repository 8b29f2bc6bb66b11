#!/usr/bin/env python3
"""Every relative link of README.md and docs/*.md names a file of the checkout, and a link to a
heading of a Markdown page names one that the page has (GitHub's anchors)."""
import glob
import os
import re
import sys

def anchors(path):
    """GitHub's anchors of a page's headings: lower case, punctuation dropped, spaces as '-'."""
    found = set()
    with open(path, encoding="utf-8") as page:
        for line in page:
            heading = re.match(r"#+\s+(.*)", line)
            if heading:
                text = re.sub(r"[^\w\- ]", "", heading.group(1).strip().lower())
                found.add(text.replace(" ", "-"))
    return found


def main(source):
    pages = [os.path.join(source, "README.md")] + sorted(glob.glob(os.path.join(source, "docs", "*.md")))
    problems, links = [], 0
    for page in pages:
        text = open(page, encoding="utf-8").read()
        text = re.sub(r"```.*?```", "", text, flags=re.S)  # code blocks hold no links
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if re.match(r"[a-z]+:", target):
                continue
            file, _, anchor = target.partition("#")
            path = os.path.normpath(os.path.join(os.path.dirname(page), file)) if file else page
            links += 1
            where = f"{os.path.relpath(page, source)}: {target}"
            if not os.path.exists(path):
                problems.append(f"{where}: no such file")
            elif anchor and anchor not in anchors(path):
                problems.append(f"{where}: no such heading")
    for problem in problems:
        print(problem)
    print(f"{links} links checked, {len(problems)} broken")
    return 1 if problems or links == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
