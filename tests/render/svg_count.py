# Parses an SVG with Python's XML parser (fails on malformed XML) and prints its root
# element and the numbers of <path> and <animateTransform> elements.
import sys
import xml.dom.minidom

doc = xml.dom.minidom.parse(sys.argv[1])
print(doc.documentElement.tagName,
      len(doc.getElementsByTagName("path")),
      len(doc.getElementsByTagName("animateTransform")))
