# kinegen camera file: pinhole + OpenCV distortion (k1, k2, p1, p2, k3); poses as
# rotation (row by row) and translation, x_right = R x_left + t, x_tool = R x_left + t.
units:
  length: mm
left:
  image_size: [960, 640]
  focal: [2668.1824877816493, 2669.5088146289791]
  principal_point: [479.30463914789283, 315.98884509076123]
  distortion: [-0.064520412496909138, -0.65367631966380535, 0.00020686153568682576, -0.00051589460248683779, 0]
right:
  image_size: [960, 21516530694487884]
tool_from_left:
  rotation: [0.99995123301793754, -0.00044132151494717756, -0.009865945838133227]
