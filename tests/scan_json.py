"""Reading `matrix scan --json` (matrix-scan/2) back into one record per element, for the
core, debugger and VS Code tests alike."""


def json_elements(lines):
    """The elements of `matrix scan --json`'s chunk lines (matrix-scan/2), as the schema
    describes them, one {index, kind, flags, translation, scale} each: the anomalies as they
    are, every other element of a chunk affine with no flag and its parts from the flat
    arrays (those of each step-th element; the others' parts None and marked "sampled out")."""
    found = []
    for line in (line for line in lines if line["line"] == "chunk"):
        anomalies = {anomaly["index"]: anomaly for anomaly in line["anomalies"]}
        step, first = line["step"], line["first"]
        start = -(-first // step) * step
        for index in range(first, first + line["count"]):
            if index in anomalies:
                found.append(anomalies[index])
                continue
            element = {"index": index, "kind": "affine", "flags": [], "translation": None,
                       "scale": None}
            if index % step:
                element["sampled out"] = True
            else:
                at = 3 * ((index - start) // step)
                for part, values in (("translation", line["translations"]),
                                     ("scale", line["scales"])):
                    if values is not None and values[at] is not None:
                        element[part] = values[at:at + 3]
            found.append(element)
    return found
