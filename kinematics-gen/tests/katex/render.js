// Reads JSON {"display": [...], "inline": [...]} on stdin and renders every
// string with KaTeX, throwing on any error; prints how many rendered.
const katex = require("katex");
let input = "";
process.stdin.on("data", (d) => (input += d));
process.stdin.on("end", () => {
  const { display, inline } = JSON.parse(input);
  let n = 0;
  for (const [list, displayMode] of [[display, true], [inline, false]]) {
    for (const tex of list) {
      const html = katex.renderToString(tex, { displayMode, throwOnError: true, strict: "error" });
      if (!html.includes("katex")) throw new Error("no output for " + tex);
      n += 1;
    }
  }
  console.log(`rendered ${n}`);
});
