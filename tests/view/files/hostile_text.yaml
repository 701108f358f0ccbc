# Text that must stay text in the page and in the generated JavaScript: a
# description with a line end, U+2028 and U+2029 (which end a JavaScript
# comment), a script end tag and an HTML comment opener; joint names with
# quotes, backslashes and tags.
name: hostile_text
description: "line one\nalert('description ran') // \u2028 alert(2) \u2029 </script><script>alert(3)</script> <!-- \\ \" '"
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {name: "</script><script>alert('name')</script>", type: revolute, a: 0.3, d: 0.1, alpha: 90, theta: 0, limits: [-170, 170]}
  - {name: "q\"uote\\back'slash <!--", type: revolute, a: 0.25, d: 0, alpha: 0, theta: 0, limits: [-170, 170]}
  - {name: "ünïcødé → ∞", type: prismatic, a: 0, d: 0.05, alpha: 0, theta: 0, limits: [0, 0.2]}
