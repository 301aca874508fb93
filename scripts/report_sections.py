"""Shared by the merge_*.py scripts: read a report directory's report.json and report.md, put a
section into each, write them back.

    rep = Report(dir)            # raises OSError / ValueError with the file name
    rep.json["key"] = {...}
    rep.set_section("## Title", ["line", ...])   # replaces an earlier section of that title
    rep.save()
"""
import json
import os


class Report:
    def __init__(self, directory):
        self.json_path = os.path.join(directory, "report.json")
        self.md_path = os.path.join(directory, "report.md")
        with open(self.json_path) as f:
            try:
                self.json = json.load(f)
            except json.JSONDecodeError as e:
                raise ValueError(f"{self.json_path}: {e}") from None
        with open(self.md_path) as f:
            self.md = f.read()

    def set_section(self, mark, lines):
        """Appends `mark` and `lines` to report.md, dropping an earlier section of that title
        (up to the next "## " heading)."""
        text = self.md
        if mark in text:
            head, tail = text.split(mark, 1)
            nxt = tail.find("\n## ")
            text = head.rstrip() + "\n" + (tail[nxt:] if nxt >= 0 else "")
        self.md = text.rstrip() + "\n\n" + "\n".join([mark, ""] + list(lines)).rstrip() + "\n"

    def save(self):
        with open(self.json_path, "w") as f:
            json.dump(self.json, f, indent=2)
            f.write("\n")
        with open(self.md_path, "w") as f:
            f.write(self.md)


def add_to_report(directory, key, value, mark, lines, image=None, alt=""):
    """report.json[key] = value and the section `mark` of report.md = `lines`, with `image` (a
    path, shown relative to the report folder when inside it) below them."""
    rep = Report(directory)
    rep.json[key] = value
    lines = list(lines)
    if image is not None:
        img = os.path.abspath(image)
        root = os.path.abspath(directory)
        rel = os.path.relpath(img, root) if img.startswith(root + os.sep) else img
        lines += ["", f"![{alt}]({rel})"]
    rep.set_section(mark, lines)
    rep.save()

