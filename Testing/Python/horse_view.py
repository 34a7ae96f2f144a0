# The render view of the pvpython image tests: fixed size, background and
# camera (from the horse's side), the proxy coloured by EdgeLengthDeviation
# on 0 to 0.02 (the default method's own deviations, so that a change of
# them shows), the animation at `time`.
from paraview.simple import ColorBy, CreateRenderView, GetAnimationScene, GetColorTransferFunction, Render, Show


def horse_view(proxy, time):
    view = CreateRenderView()
    view.ViewSize = [400, 300]
    view.OrientationAxesVisibility = 0
    view.Background = [0.82, 0.85, 0.9]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = Show(proxy, view)
    ColorBy(display, ("CELLS", "EdgeLengthDeviation"))
    lut = GetColorTransferFunction("EdgeLengthDeviation")
    lut.ApplyPreset("Reds", True)
    lut.InvertTransferFunction()
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(0.0, 0.02)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = time
    view.CameraPosition = [4.2, 0.9, -0.3]
    view.CameraFocalPoint = [0.0, 0.7, -0.3]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraViewAngle = 30.0
    Render(view)
    return view
