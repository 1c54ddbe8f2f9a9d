/* data-theme before the first style; why, and the tests: src/ui/theme.ts */
((from, theme) => {
  if (from === "address") theme = new URLSearchParams(location.search).get("theme");
  if (from === "choice")
    try {
      theme = localStorage.getItem("kwaterniony:theme");
    } catch (e) {}
  if (theme === "light" || theme === "dark") document.documentElement.setAttribute("data-theme", theme);
})(document.currentScript && document.currentScript.getAttribute("data-from"), null);
