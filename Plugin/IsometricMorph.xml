<ServerManagerConfiguration>
  <!-- The settings both filters share (vtkIsometricMorph and
       vtkIsometricTemporalInterpolator declare the same Set methods): one
       definition, inherited by each filter's proxy. -->
  <ProxyGroup name="internal_filters">
    <SourceProxy name="IsometricMorphSettings" class="vtkIsometricMorph">
      <IntVectorProperty name="Method" command="SetMethod"
                         number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Refined"/>
          <Entry value="0" text="ShapeSpace"/>
          <Entry value="1" text="Linear"/>
          <Entry value="2" text="DeformationGradient"/>
        </EnumerationDomain>
        <Documentation>
          Refined (default): the deformation-gradient frame refined by a few
          as-rigid-as-possible iterations toward triangles with the shape
          space's interpolated edge lengths; the most isometric method on
          every measured pair. Its solves weigh every edge alike
          (StitchingWeights applies to DeformationGradient only).
          ShapeSpace: the paper's shape-space morph (see Reconstruction).
          Linear: the linear blend of the aligned point coordinates, for
          comparison (what the Temporal Interpolator does; it shrinks parts
          that rotate). DeformationGradient: Xu et al. 2005, each triangle's
          rotation interpolated from the identity and its stretch linearly,
          the points by one least-squares (Poisson) solve; each rotation is
          that of the triangle's deformation gradient pooled with its
          neighbours', so that slivers do not make it jump under noise, and
          rotations near 180 degrees are unwrapped so neighbours turn the
          same way.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RefinementIterations" command="SetRefinementIterations"
                         number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="3"/>
        </Hints>
        <Documentation>
          Refined only: iterations of the refinement (each one rotation fit
          per triangle and one solve). More is more isometric and slower; 10
          balances the two (see the benchmark report's quality/time curve):
          about as isometric as 30 plain iterations at under twice the cost
          of 5. Use 30 for the most isometric frames at about three times
          the cost.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AccelerationHistory" command="SetAccelerationHistory"
                         number_of_elements="1" default_values="5" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="3"/>
        </Hints>
        <Documentation>
          Refined only: how many past iterations the Anderson acceleration
          combines (default 5). 0 runs the plain local/global iterations,
          which need several times more iterations for the same accuracy.
          Each accelerated step is over-relaxed: it goes 1.8 times as far
          as the combination's own step.
          An accelerated step that raises the energy is replaced by the
          plain one, so the energy never rises.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MiddleFrameIterations" command="SetMiddleFrameIterations"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="3"/>
        </Hints>
        <Documentation>
          Refined only: iterations of the middle frame, refined once when the
          poses are set up, for every frame to start from (0, the default:
          frames start from the deformation-gradient frame). 12, with 4
          refinement iterations, is more accurate than the default at t =
          0.25 and 0.5, at under three quarters of its time a frame, for a longer
          set-up; but the morph is then less continuous in the poses: noise
          on a pose moves it further (see the benchmark report). No effect
          on triangulated polygons and skeletons, whose morphs are exact.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NormalWeight" command="SetNormalWeight"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="3"/>
        </Hints>
        <Documentation>
          Refined only: pull of each triangle's plane toward the SLERP of its
          two normals, relative to how far the starting frame is from the
          interpolated edge lengths, so that one weight does the same on
          poses near and far from isometric. 0 fits edge lengths best; 0.2
          with 30 iterations keeps normals closer to their interpolation
          than plain iterations at the same length error, still more
          accurate than NRIC, for about a third more time a frame.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StitchingWeights" command="SetStitchingWeights"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Uniform"/>
          <Entry value="1" text="Area"/>
          <Entry value="2" text="Cotangent"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="2"/>
        </Hints>
        <Documentation>
          DeformationGradient only (Refined always weighs every edge alike):
          how each triangle's edges weigh in the Poisson solve. Cotangent (default) is the Poisson energy itself and
          gives the smallest worst-case errors; Area and Uniform are simpler.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Reconstruction" command="SetReconstruction"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="LeastSquares"/>
          <Entry value="1" text="Paper"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Method" value="0"/>
        </Hints>
        <Documentation>
          How a mesh is rebuilt from the interpolated shape-space point.
          LeastSquares (default): every triangle is placed along its own
          spanning-tree path, then the pieces are stitched by one sparse
          least-squares solve; several times more isometric on real meshes.
          Paper: the paper's rule, each point the mean of its candidate
          positions (kept within CandidateBudget).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Alignment" command="SetAlignment"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Align the target rigidly onto the source first (best rotation and
          translation, never a reflection). Keep it on: without it even a
          rigid motion is not morphed rigidly.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Extrapolate" command="SetExtrapolate"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Continue the morph past its poses for a time outside [0, 1]:
          lengths linearly (kept positive), normals, bone directions and the
          rigid motion along their great circles; arrays hold their end
          values. Off: the morph holds its end poses.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ArcWeights" command="SetArcWeights"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="DihedralChange"/>
          <Entry value="1" text="Stable"/>
        </EnumerationDomain>
        <Documentation>
          ShapeSpace (and Refined on triangulated polygons) only. The
          spanning tree of the dual graph the shape space is rebuilt along.
          DihedralChange (the paper): the minimum spanning tree weighted by
          the change of dihedral angle between the poses, which follows the
          rigid parts; noise on a pose picks another tree, so the morph jumps.
          Stable: from the connectivity alone, so no pose changes it; with
          LeastSquares every triangle is placed on its own, in the plane of
          its normal's SLERP and turned by the best fit of its edges to their
          directions' SLERPs, then all are stitched (a triangulated polygon
          keeps one tree, and stays exact); the Paper reconstruction takes
          one breadth-first tree from the centre of each component of the
          dual graph. What can still jump is a triangle that turns by nearly
          a half turn between the poses.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="CandidateBudget" command="SetCandidateBudget"
                            number_of_elements="1" default_values="4194304"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="1024"/>
        <Documentation>
          Paper reconstruction only: how many candidate positions (32 bytes
          each) are stored in all before nearby candidates are merged into
          their weighted mean. The paper's rule makes up to 10^17 candidates
          per point on large meshes; the default (128 MiB) keeps small meshes
          exact.
        </Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="RootPoint" command="SetRootPoint"
                            number_of_elements="1" default_values="-1"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>
          Skeletons only: the joint (point id) whose tree is rooted there; the
          root moves linearly and every bone's direction is taken pointing
          away from it. -1 roots every tree at its lowest-numbered point.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="OutputPointsPrecision" command="SetOutputPointsPrecision"
                         number_of_elements="1" default_values="2"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
          <Entry value="2" text="Same as input"/>
        </EnumerationDomain>
        <Documentation>
          Precision of the output points.
        </Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="IsometricMorph"
                 class="vtkIsometricMorph"
                 label="Isometric Morph"
                 base_proxygroup="internal_filters"
                 base_proxyname="IsometricMorphSettings">
      <Documentation
        long_help="Morph between two poses of one triangle mesh as isometrically as possible."
        short_help="Isometric morph of two poses.">
        Isometric Morph produces the in-between pose S(t) of two poses of
        the same triangle mesh (same points, same triangles in the same
        order) or skeleton, moving as isometrically as possible, after
        Wuhrer et al., "Morphing of Triangular Meshes in Shape Space". The
        target is aligned rigidly onto the source. The default method,
        Refined, starts from the deformation-gradient morph and refines it
        toward triangles whose edge lengths are the linearly interpolated
        ones; ShapeSpace is the paper's own morph, Linear the plain blend.
        Skeletons (line cells) are morphed exactly in the paper's skeleton
        shape space. The filter reports time steps on [0, 1]: play the
        animation to play the morph. The output is the source with its
        points at S(t), the cell array EdgeLengthDeviation (each cell's
        largest relative deviation from the interpolated lengths), the point
        array ReconstructionSpread (how far a point's copies or candidates
        disagree, ShapeSpace only) and field data: MorphTime, and what the
        method counted (ClampedPlacements; for the Paper reconstruction
        MaxCandidatesPerPoint, TotalCandidates, StoredCandidates and
        CandidatesMerged).
      </Documentation>

      <!-- Input ports: the source pose and the target pose. -->
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkDataObjectTree"/>
        </DataTypeDomain>
        <Documentation>
          The source pose (t = 0): a triangle mesh, or a skeleton made of
          line cells forming a tree, or a multiblock of them (each block is
          morphed on its own; other blocks are blended linearly).
        </Documentation>
      </InputProperty>
      <InputProperty name="Target" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkDataObjectTree"/>
        </DataTypeDomain>
        <Documentation>
          The target pose (t = 1): the same mesh as Input (same number of
          points, same triangles in the same order) in another pose.
        </Documentation>
      </InputProperty>

      <!-- Settings. -->
      <IntVectorProperty name="InterpolateRigidMotion" command="SetInterpolateRigidMotion"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Keep each pose in its own place: the morph is computed on the
          aligned poses, then carried along the rigid motion between them,
          interpolated (rotation by quaternion SLERP, the centroid moved
          linearly), so that t = 0 is the source and t = 1 the target where
          they are. Off: the morph stays in the source's place and ends at the
          target aligned onto the source.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps"
                         number_of_elements="1" default_values="21">
        <IntRangeDomain name="range" min="2" max="100000"/>
        <Documentation>
          Number of time steps reported to the animation, evenly spaced on
          [0, 1]. Any time in between can still be requested.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MorphTime" command="SetMorphTime"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          The morph parameter used only when the pipeline requests no time
          (the animation time is used otherwise).
        </Documentation>
      </DoubleVectorProperty>

      <!-- Information properties: the time steps the animation plays. -->
      <DoubleVectorProperty name="TimestepValues" information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>
          The morph's time steps, reported to the animation.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
        <Documentation>
          The morph's time range, [0, 1].
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Morph">
        <Property name="Method"/>
        <Property name="RefinementIterations"/>
        <Property name="AccelerationHistory"/>
        <Property name="MiddleFrameIterations"/>
        <Property name="NormalWeight"/>
        <Property name="Reconstruction"/>
        <Property name="StitchingWeights"/>
        <Property name="Alignment"/>
        <Property name="InterpolateRigidMotion"/>
        <Property name="Extrapolate"/>
        <Property name="MorphTime"/>
        <Property name="NumberOfTimeSteps"/>
      </PropertyGroup>
      <PropertyGroup label="Advanced">
        <Property name="ArcWeights"/>
        <Property name="CandidateBudget"/>
        <Property name="RootPoint"/>
        <Property name="OutputPointsPrecision"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Temporal"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="IsometricTemporalInterpolator"
                 class="vtkIsometricTemporalInterpolator"
                 label="Isometric Temporal Interpolator"
                 base_proxygroup="internal_filters"
                 base_proxyname="IsometricMorphSettings">
      <Documentation
        long_help="Play a series of keyframe poses of one mesh or skeleton with isometric in-betweens."
        short_help="Temporal Interpolator that keeps lengths.">
        Isometric Temporal Interpolator is the Temporal Interpolator for
        poses: its input is a series of keyframes (a .pvd, a file series,
        any reader with time steps) that are poses of one triangle mesh or
        skeleton. Between two keyframes it outputs the isometric morph of
        Isometric Morph between them, each in its own place; at a
        keyframe's time, exactly that keyframe. Float and double point and
        cell arrays are interpolated linearly. Multiblock input: each block
        is morphed on its own; a block that is neither a surface nor a
        skeleton (a point cloud, a volume mesh) is blended linearly, with a
        warning. The setup of the two most recent segments is kept, so
        playing forward costs one setup per segment. Field data Segment and
        MorphTime say which segment and where in it.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkDataObjectTree"/>
        </DataTypeDomain>
        <Documentation>
          The keyframes: a temporal series of poses of one triangle mesh or
          skeleton (polydata, or multiblock of them).
        </Documentation>
      </InputProperty>

      <DoubleVectorProperty name="DiscreteTimeStepInterval" command="SetDiscreteTimeStepInterval"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          If above 0, the output time steps are the first keyframe's time
          plus multiples of this interval, up to the last keyframe (never
          past it, unlike the Temporal Interpolator, which rounds the count
          up), and ResampleFactor is ignored.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ResampleFactor" command="SetResampleFactor"
                         number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>
          Output time steps per segment between two keyframes (the last
          keyframe is included). 0, with DiscreteTimeStepInterval 0, gives
          continuous time: any time can be requested.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Interpolation" command="SetInterpolation"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Piecewise"/>
          <Entry value="1" text="Smooth"/>
        </EnumerationDomain>
        <Documentation>
          Piecewise: each segment between two keyframes is its own morph
          (exactly Isometric Morph on the pair), so motion changes speed
          abruptly at every keyframe. Smooth: a curve through the keyframes
          whose velocity is continuous: each keyframe gets the weighted mean
          of its two segments' velocities, and the lengths follow
          Catmull-Rom's spline of the keyframes' lengths (skeletons exactly;
          surfaces pulled toward them by the refinement).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfCachedSegments" command="SetNumberOfCachedSegments"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="2" max="1000"/>
        <Documentation>
          How many recently used segments keep their setup (alignment,
          encoding, factorisation; about 1.5 KB per triangle each at most).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfSegmentSetups" command="GetNumberOfSegmentSetups"
                         information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>
          How many segment setups this filter has made so far: each segment
          is set up once while it stays cached, so a count above the number
          of segments played means the cache is too small for the order
          the frames are asked in.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TimestepValues" information_only="1"
                            repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>
          The resampled time steps, reported to the animation.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
        <Documentation>
          The keyframes' time range.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Time">
        <Property name="Interpolation"/>
        <Property name="ResampleFactor"/>
        <Property name="DiscreteTimeStepInterval"/>
        <Property name="Extrapolate"/>
      </PropertyGroup>
      <PropertyGroup label="Morph">
        <Property name="Method"/>
        <Property name="RefinementIterations"/>
        <Property name="AccelerationHistory"/>
        <Property name="MiddleFrameIterations"/>
        <Property name="NormalWeight"/>
        <Property name="Reconstruction"/>
        <Property name="StitchingWeights"/>
        <Property name="Alignment"/>
      </PropertyGroup>
      <PropertyGroup label="Advanced">
        <Property name="NumberOfCachedSegments"/>
        <Property name="ArcWeights"/>
        <Property name="CandidateBudget"/>
        <Property name="RootPoint"/>
        <Property name="OutputPointsPrecision"/>
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Temporal"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <SourceProxy name="BVHReader" class="vtkBVHReader" label="BVH Reader">
      <Documentation
        long_help="Read a BVH motion-capture clip as a skeleton, one time step per frame."
        short_help="Read BVH motion capture.">
        Reads the Biovision Hierarchy (.bvh) files that CMU, Mixamo,
        Bandai-Namco and most motion-capture tools export. The output is a
        skeleton: one point per joint and end site, in the order the
        HIERARCHY lists them, and one line per (parent, child) pair, with
        point arrays JointName, Depth, Parent and JointId (global ids) and
        field data FrameTime and Frame. Each frame read (every
        FrameStride-th) is a time step at its own time (the file's Frame
        Time apart); a time gives the frame at or before it,
        by forward kinematics (Euler rotations in the order the channels
        list them). Apply Isometric Temporal Interpolator to resample the
        clip with every bone keeping its length. A bad file is refused with
        an error naming its line.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .bvh file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues"
                            repeatable="1"
                            information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The time of each frame read.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale"
                            command="SetScale"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1e-6" max="1e6"/>
        <Documentation>
          Factor on every position: 0.01 reads a clip in centimetres in
          metres.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FrameStride"
                         command="SetFrameStride"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>
          Every FrameStride-th frame, from frame 0, becomes a time step; the
          times stay the frames' own, so the clip keeps its duration.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RestPose"
                         command="SetRestPose"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None (the motion)"/>
          <Entry value="1" text="Frame 0"/>
          <Entry value="2" text="Zero pose"/>
        </EnumerationDomain>
        <Documentation>
          None: the motion, one time step per frame. Frame 0 or Zero pose
          (the hierarchy's own: no rotation, every joint at its OFFSET,
          usually a T-pose): that one pose, without time steps, for example
          as a morph's source.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="bvh" file_description="BVH Motion Capture Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
