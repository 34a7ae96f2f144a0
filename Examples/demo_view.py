# The render view both demo scripts draw in: a fixed size, no orientation
# axes, and a plain background of our own (ParaView 5.11 otherwise takes the
# background from its colour palette and ignores Background).
from paraview.simple import CreateRenderView


def demo_view(size, background):
    view = CreateRenderView()
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.Background = background
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view
