// The side panel of the view: joint sliders (degrees and radians), a q box,
// display toggles, the DH/MDH table or the URDF joint origins, the IK target
// and its solutions, and the calibration's parameters. Plain DOM.

function element(tag, attributes = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) {
    if (k === "text") e.textContent = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

function section(title) {
  const s = element("section", {}, element("h2", { text: title }));
  document.getElementById("panel").append(s);
  return s;
}

const degrees = (r) => (r * 180) / Math.PI;

// A slider's range: the joint's limits, or one turn / one reach when a limit is infinite.
function sliderRange(robot, i) {
  const revolute = robot.jointTypes[i] !== "prismatic";
  const fallback = revolute ? Math.PI : Math.max(robot.reach, 1e-9);
  const lo = Number.isFinite(robot.lower[i]) ? robot.lower[i] : -fallback;
  const hi = Number.isFinite(robot.upper[i]) ? robot.upper[i] : fallback;
  return [lo, hi];
}

export function buildPanels(data, actions) {
  const robot = data.robot;
  const head = document.getElementById("panel");
  head.append(element("h1", { text: robot.description || robot.name }),
              element("p", { class: "source", text: `${robot.source} · ${robot.dof} joints · lengths in ${robot.lengthUnit}` }));

  // Joints
  const joints = section("Joints");
  const sliders = [], labels = [];
  data.joints.forEach((j, i) => {
    const [lo, hi] = sliderRange(robot, i);
    const slider = element("input", { type: "range", min: lo, max: hi, step: hi > lo ? (hi - lo) / 2000 : "any", class: "joint", "data-joint": i });
    const label = element("span", { class: "value" });
    slider.addEventListener("input", () => {  // this joint only: the others keep their exact values
      const q = actions.joints();
      q[i] = Number(slider.value);
      actions.setJoints(q);
    });
    sliders.push(slider);
    labels.push(label);
    joints.append(element("div", { class: "joint-row" }, element("span", { class: "name", text: j.name }), slider, label));
  });
  const qBox = element("input", { type: "text", id: "q-box", placeholder: "q1,q2,... (rad; prismatic in " + robot.lengthUnit + ")" });
  const qMessage = element("div", { class: "message" });
  qBox.addEventListener("change", () => {
    const values = qBox.value.split(/[\s,]+/).filter((s) => s.length).map(Number);
    try {
      actions.setJoints(values);
      qMessage.textContent = "";
    } catch (e) {
      qMessage.textContent = `expected ${robot.dof} numbers, given ${values.length}${values.some((v) => !Number.isFinite(v)) ? " (not all numbers)" : ""}`;
    }
  });
  joints.append(element("label", { text: "q vector" }), qBox, qMessage);

  // Display
  const display = section("Display");
  const toggle = (text, on, action) => {
    const box = element("input", { type: "checkbox" });
    box.checked = on;
    box.addEventListener("change", () => action(box.checked));
    display.append(element("label", { class: "toggle" }, box, text));
    action(on);
  };
  toggle("frame axes (x red, y green, z blue)", true, actions.frameAxes);
  toggle("joint axes (orange)", true, actions.jointAxes);
  data.arms.forEach((a, i) => toggle(`${a.label}`, true, (on) => actions.showArm(i, on)));
  toggle("IK solutions (ghosts)", true, actions.showGhosts);
  if (data.meshes && data.meshes.length) toggle("cylinders for links with meshes", false, actions.cylinders);

  // A loop through a tree
  if (data.tree) {
    const loop = section("Loop");
    loop.append(element("p", { text: `${data.tree.way}. The tree is grey, the loop's way ${data.arms.length > 1 ? "the arms" : "blue"}; ` +
                                     "the sliders move the loop's joints, the tree's other joints stay at the shown posture." }));
    for (const u of data.tree.unseen) loop.append(element("p", { class: "note", text: u }));
  }

  // Table
  const table = section(data.table.title);
  const rows = [];
  const t = element("table", { class: "chain" });
  t.append(element("tr", {}, ...data.table.columns.map((c) => element("th", { text: c }))));
  data.table.rows.forEach((r, i) => {
    const tr = element("tr", {}, ...r.map((c) => element("td", { text: c })));
    const frame = data.table.frames[i];
    tr.addEventListener("mouseenter", () => actions.highlightFrame(frame));
    tr.addEventListener("mouseleave", () => actions.highlightFrame(-1));
    rows.push([frame, tr]);
    t.append(tr);
  });
  table.append(element("div", { class: "scroll" }, t));

  // IK
  const ik = section("Inverse kinematics");
  const target = element("input", { type: "text", id: "target-box", placeholder: "x,y,z,roll,pitch,yaw" });
  const ikMessage = element("div", { class: "message" });
  const solve = element("button", { text: "solve", id: "ik-panel-solve" });
  const list = element("ol", { id: "solutions" });
  solve.addEventListener("click", () => {
    const v = target.value.split(/[\s,]+/).filter((s) => s.length).map(Number);
    if (v.length !== 6 || v.some((x) => !Number.isFinite(x))) { ikMessage.textContent = "expected 6 numbers: x,y,z,roll,pitch,yaw"; return; }
    ikMessage.textContent = "";
    actions.solveTarget(v);
  });
  ik.append(element("label", { text: `target (${robot.lengthUnit}, rad)` }), target, solve, ikMessage,
            element("p", { class: "note", id: "ik-source" }), list);
  const short = (v) => (Math.abs(v) < 1e-9 ? 0 : Number(v.toPrecision(6)));
  if (data.target) target.value = data.target.xyzrpy.map(short).join(",");
  ik.hidden = !!data.tree;  // a loop's chain moves link A too: its IK is not the page's to show

  // Calibration
  if (data.parameters || data.measurements) {
    const cal = section(data.parameters ? "Calibration" : "Measurements");
    if (data.measurements) {
      const m = data.measurements;
      cal.append(element("p", { text: `${m.points.length} measured points (black); residual arrows from the predicted to the measured point. ` +
                                      `RMS nominal ${m.rms.nominal.toPrecision(4)} ${robot.lengthUnit}, calibrated ${m.rms.calibrated.toPrecision(4)} ${robot.lengthUnit}.` }));
      const which = element("select", {}, element("option", { value: "calibrated", text: "after (calibrated arm)" }),
                            element("option", { value: "nominal", text: "before (nominal arm)" }));
      const scale = element("input", { type: "number", value: m.suggestedScale.calibrated, min: 1, step: 1 });
      const redraw = () => actions.residuals(which.value, Math.max(1, Number(scale.value) || 1));
      which.addEventListener("change", () => { scale.value = m.suggestedScale[which.value]; redraw(); });
      scale.addEventListener("change", redraw);
      cal.append(element("label", { text: "residuals " }, which), element("label", { text: " arrows x " }, scale));
      // Each measurement's posture: the joints at which it was taken.
      const posture = element("input", { type: "number", id: "posture", value: 1, min: 1, max: m.points.length, step: 1 });
      posture.addEventListener("change", () => {
        const k = Math.min(m.points.length, Math.max(1, Math.round(Number(posture.value)) || 1));
        actions.setJoints(m.points[k - 1].q);
      });
      cal.append(element("label", { text: " show posture " }, posture));
    }
  }
  if (data.parameters) {
    const cal = document.querySelector("#panel section:last-of-type");
    const p = data.parameters;
    const identified = element("table", { class: "params" });
    identified.append(element("tr", {}, element("th", { text: "identified" }), element("th", { text: "value" })));
    for (const x of p.identified) identified.append(element("tr", {}, element("td", { text: x.name }), element("td", { text: `${x.value.toPrecision(4)} ${x.unit}` })));
    cal.append(element("h3", { text: `${p.identified.length} identified parameters` }), identified);
    const eliminated = element("table", { class: "params" });
    eliminated.append(element("tr", {}, element("th", { text: "eliminated" }), element("th", { text: "why" })));
    for (const x of p.eliminated) eliminated.append(element("tr", {}, element("td", { text: x.name }), element("td", { text: x.reason })));
    cal.append(element("h3", { text: `${p.eliminated.length} eliminated (${p.measurement} measurements)` }), eliminated);
  }
  const notesSection = section("Notes");

  return {
    showJoints(q) {
      q.forEach((v, i) => {
        sliders[i].value = v;
        labels[i].textContent = robot.jointTypes[i] === "prismatic"
          ? `${v.toFixed(4)} ${robot.lengthUnit}` : `${degrees(v).toFixed(2)}° ${v.toFixed(4)} rad`;
      });
      qBox.value = q.map((v) => Number(v.toPrecision(8))).join(",");
    },
    showSolutions(solutions, selected, solved) {
      list.replaceChildren(...solutions.map((s, i) => {
        const flags = [s.withinLimits ? null : "outside limits", s.singular ? "singular" : null,
                       s.positionOnly ? "position only" : null].filter(Boolean);
        const li = element("li", { class: i === selected ? "selected" : "", text: `${s.q.map((v) => v.toFixed(3)).join(", ")}${flags.length ? "  (" + flags.join(", ") + ")" : ""}` });
        li.addEventListener("click", () => actions.selectSolution(i));
        return li;
      }));
      document.getElementById("ik-source").textContent = solutions.length
        ? `${solutions.length} solutions (${solutions[0].source}); click one to select it`
        : solved ? "no solution found" : "enter a target, or give --target to kinegen view";
    },
    showTarget(xyzrpy) { target.value = xyzrpy.map(short).join(","); },
    highlightRow(frame) { for (const [f, tr] of rows) tr.classList.toggle("hover", f === frame); },
    showNotes(notes) {
      notesSection.replaceChildren(element("h2", { text: "Notes" }), ...notes.map((n) => element("p", { class: "note", text: n })));
      notesSection.hidden = notes.length === 0;
    },
  };
}
