// KaTeX's render() refuses documents in quirks mode; happy-dom starts in one unless told.
if (typeof document !== "undefined" && document.compatMode !== "CSS1Compat") {
  Object.defineProperty(document, "compatMode", { value: "CSS1Compat", configurable: true });
}
