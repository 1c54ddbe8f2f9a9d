/* Sets data-theme before the page's first style (why: src/ui/theme.ts). ES5, no imports. */
(() => {
  var from = document.currentScript && document.currentScript.getAttribute("data-from");
  var theme = null;
  if (from === "address") theme = new URLSearchParams(location.search).get("theme");
  if (from === "choice") {
    try {
      theme = localStorage.getItem("kwaterniony:theme");
    } catch (e) {
      theme = null;
    }
  }
  if (theme === "light" || theme === "dark") document.documentElement.setAttribute("data-theme", theme);
})();
