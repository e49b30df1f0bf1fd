<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>ColourBar</name>
    <message>
        <source>mm</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>µm</source>
        <translation>微米</translation>
    </message>
</context>
<context>
    <name>DeviceCheckWizard</name>
    <message>
        <source>Device check</source>
        <translation>设备检查</translation>
    </message>
    <message>
        <source>Depth camera: %1</source>
        <translation>深度相机：%1</translation>
    </message>
    <message>
        <source>Robot board: %1</source>
        <translation>机器人主板：%1</translation>
    </message>
</context>
<context>
    <name>DeviceListPage</name>
    <message>
        <source>Depth camera (simulated)</source>
        <translation>深度相机（模拟）</translation>
    </message>
    <message>
        <source>Composite sensor (simulated)</source>
        <translation>复合传感器（模拟）</translation>
    </message>
    <message>
        <source>Robot (simulated)</source>
        <translation>机器人（模拟）</translation>
    </message>
    <message>
        <source>Depth camera (Kinect v2)</source>
        <translation>深度相机（Kinect v2）</translation>
    </message>
    <message>
        <source>Arduino: composite sensor or robot</source>
        <translation>Arduino：复合传感器或机器人</translation>
    </message>
    <message>
        <source>Depth camera</source>
        <translation>深度相机</translation>
    </message>
    <message>
        <source>Other USB device</source>
        <translation>其他 USB 设备</translation>
    </message>
    <message>
        <source>Attached devices</source>
        <translation>已连接的设备</translation>
    </message>
    <message>
        <source>Devices headscan knows are checked for testing. The simulated devices are always available.</source>
        <translation>headscan 已知的设备已勾选以进行测试。模拟设备始终可用。</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>USB id</source>
        <translation>USB 标识</translation>
    </message>
    <message>
        <source>Scan again</source>
        <translation>重新扫描</translation>
    </message>
    <message>
        <source>Simulated Kinect v2</source>
        <translation>模拟 Kinect v2</translation>
    </message>
    <message>
        <source>Simulated composite sensor (IMU, compass, encoders)</source>
        <translation>模拟复合传感器（IMU、罗盘、编码器）</translation>
    </message>
    <message>
        <source>Simulated robot (13/16 rpm)</source>
        <translation>模拟机器人（13/16 转/分）</translation>
    </message>
    <message>
        <source>USB device</source>
        <translation>USB 设备</translation>
    </message>
    <message>
        <source>Robot board (serial port)</source>
        <translation>机器人主板（串口）</translation>
    </message>
    <message>
        <source>Bus / address or port</source>
        <translation>总线 / 地址或端口</translation>
    </message>
    <message>
        <source>Robot board on serial port:</source>
        <translation>机器人主板所在串口：</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>添加</translation>
    </message>
    <message>
        <source>Scanning USB and serial ports</source>
        <translation>正在扫描 USB 和串口</translation>
    </message>
    <message>
        <source>Robot board (%1)</source>
        <translation>机器人主板（%1）</translation>
    </message>
    <message numerus="yes">
        <source>%n serial port(s) that may be a robot board.</source>
        <translation>
            <numerusform>%n 个可能是机器人主板的串口。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n USB device(s) found, %1 of them known to headscan. %2</source>
        <translation>
            <numerusform>找到 %n 个 USB 设备，其中 %1 个为 headscan 所知。%2</numerusform>
        </translation>
    </message>
    <message>
        <source>USB could not be enumerated: %1. %2 The simulated devices are always offered.</source>
        <translation>无法枚举 USB：%1。%2模拟设备始终可用。</translation>
    </message>
</context>
<context>
    <name>DeviceTestPage</name>
    <message>
        <source>Device tests</source>
        <translation>设备测试</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>详情</translation>
    </message>
    <message>
        <source>Device test failed: %1</source>
        <translation>设备测试失败：%1</translation>
    </message>
    <message>
        <source>testing…</source>
        <translation>测试中…</translation>
    </message>
    <message>
        <source>Testing devices</source>
        <translation>正在测试设备</translation>
    </message>
    <message>
        <source>depth frame %1 × %2, %3% of pixels measured, %4 to %5 m</source>
        <translation>深度帧 %1 × %2，%3% 的像素有测量值，%4 至 %5 米</translation>
    </message>
    <message>
        <source>no depth frame arrived</source>
        <translation>未收到深度帧</translation>
    </message>
    <message>
        <source>the sensor sent no samples</source>
        <translation>传感器未发送任何采样</translation>
    </message>
    <message>
        <source>the robot did not answer</source>
        <translation>机器人无响应</translation>
    </message>
    <message>
        <source>found on USB; this build has no live driver for it yet, so it cannot be streamed (use the simulated devices)</source>
        <translation>已在 USB 上找到；此版本尚无其实时驱动，无法采集数据（请使用模拟设备）</translation>
    </message>
    <message>
        <source>passed</source>
        <translation>通过</translation>
    </message>
    <message>
        <source>not tested</source>
        <translation>未测试</translation>
    </message>
    <message>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>emergency-stopped</source>
        <translation>紧急停止</translation>
    </message>
    <message>
        <source>stopped by its watchdog</source>
        <translation>被看门狗停止</translation>
    </message>
    <message>
        <source>the board did not answer (details in the log)</source>
        <translation>主板没有响应（详情见日志）</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>board %1, protocol %2, firmware %3, state %4; driven %5 s at 13 / 16 rpm: %6 IMU and %7 odometry samples, wheels %8 / %9 ticks; %10</source>
        <translation>主板 %1，协议 %2，固件 %3，状态 %4；以 13 / 16 转/分运行 %5 秒：%6 个 IMU 采样和 %7 个里程计采样，车轮 %8 / %9 个脉冲；%10</translation>
    </message>
    <message>
        <source>Each device is asked for data: a depth frame, sensor samples, encoder counts. A robot&apos;s wheels turn for half a second at 13 / 16 rpm, and its accelerometer must read gravity within %1 m/s².</source>
        <translation>逐一向每个设备请求数据：一帧深度图、传感器采样、编码器计数。机器人的车轮以 13 / 16 转/分转动半秒，其加速度计读数须与重力相差不超过 %1 m/s²。</translation>
    </message>
    <message>
        <source>%1 IMU samples in %2 s (%3 Hz), %4, field %5 µT</source>
        <translation>%2 秒内 %1 个 IMU 采样（%3 Hz），%4，磁场 %5 µT</translation>
    </message>
    <message>
        <source>encoders answer: %1 / %2 ticks in %3 s at %4 / %5 rpm (a circle of %6 m)</source>
        <translation>编码器有响应：以 %4 / %5 转/分在 %3 秒内 %1 / %2 个脉冲（圆半径 %6 米）</translation>
    </message>
    <message>
        <source>|⁠g|⁠&#xa0;=&#xa0;%1&#xa0;m/s², expected %2&#xa0;±&#xa0;%3&#xa0;m/s²</source>
        <translation>|⁠g|⁠&#xa0;=&#xa0;%1&#xa0;m/s²，应为 %2&#xa0;±&#xa0;%3&#xa0;m/s²</translation>
    </message>
</context>
<context>
    <name>Document</name>
    <message>
        <source>Mesh</source>
        <translation>网格</translation>
    </message>
    <message>
        <source>Point cloud</source>
        <translation>点云</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>扫描会话</translation>
    </message>
    <message>
        <source>Selection</source>
        <translation>选区</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>比较</translation>
    </message>
</context>
<context>
    <name>FileFormats</name>
    <message>
        <source>All supported (*.ply *.obj *.stl *.off *.pcd)</source>
        <translation>所有支持的格式 (*.ply *.obj *.stl *.off *.pcd)</translation>
    </message>
    <message>
        <source>PLY meshes and clouds (*.ply)</source>
        <translation>PLY 网格与点云 (*.ply)</translation>
    </message>
    <message>
        <source>Wavefront OBJ (*.obj)</source>
        <translation>Wavefront OBJ (*.obj)</translation>
    </message>
    <message>
        <source>STL (*.stl)</source>
        <translation>STL (*.stl)</translation>
    </message>
    <message>
        <source>OFF (*.off)</source>
        <translation>OFF (*.off)</translation>
    </message>
    <message>
        <source>PCL point clouds (*.pcd)</source>
        <translation>PCL 点云 (*.pcd)</translation>
    </message>
    <message>
        <source>PLY, binary (*.ply)</source>
        <translation>PLY，二进制 (*.ply)</translation>
    </message>
    <message>
        <source>STL, binary (*.stl)</source>
        <translation>STL，二进制 (*.stl)</translation>
    </message>
</context>
<context>
    <name>HausdorffAlignPage</name>
    <message>
        <source>Alignment</source>
        <translation>对齐</translation>
    </message>
    <message>
        <source>Scans from different devices sit in different frames: bring the mesh onto the reference before measuring.</source>
        <translation>不同设备的扫描位于不同的坐标系中：测量前请先将网格对齐到参考模型。</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <source>None: the meshes are already aligned</source>
        <translation>无：网格已经对齐</translation>
    </message>
    <message>
        <source>Automatic: principal axes, then ICP</source>
        <translation>自动：主轴，然后 ICP</translation>
    </message>
    <message>
        <source>Point pairs picked on both meshes, then ICP</source>
        <translation>在两个网格上选取点对，然后 ICP</translation>
    </message>
    <message>
        <source>Solve a uniform scale too</source>
        <translation>同时求解统一缩放</translation>
    </message>
    <message>
        <source>For a reference in other units or a print of another size</source>
        <translation>用于其他单位的参考模型或其他尺寸的打印件</translation>
    </message>
    <message>
        <source>Refine point pairs with ICP</source>
        <translation>用 ICP 细化点对</translation>
    </message>
    <message>
        <source>Align</source>
        <translation>对齐</translation>
    </message>
    <message>
        <source>Point pairs: click a point on A (left), then the same point on B (right)</source>
        <translation>点对：先在 A（左）上点击一点，再在 B（右）上点击同一点</translation>
    </message>
    <message>
        <source>on A</source>
        <translation>在 A 上</translation>
    </message>
    <message>
        <source>on B</source>
        <translation>在 B 上</translation>
    </message>
    <message>
        <source>Clear pairs</source>
        <translation>清除点对</translation>
    </message>
    <message>
        <source>Alignment failed: %1</source>
        <translation>对齐失败：%1</translation>
    </message>
    <message>
        <source>Alignment cancelled.</source>
        <translation>对齐已取消。</translation>
    </message>
    <message>
        <source>Press Align to start.</source>
        <translation>按“对齐”开始。</translation>
    </message>
    <message>
        <source>Aligning…</source>
        <translation>正在对齐…</translation>
    </message>
    <message>
        <source>Aligning</source>
        <translation>对齐</translation>
    </message>
    <message>
        <source>Aligned %1 onto %2: %3</source>
        <translation>已将 %1 对齐到 %2：%3</translation>
    </message>
    <message numerus="yes">
        <source>ICP: %n iteration</source>
        <translation>
            <numerusform>ICP：%n 次迭代</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>ICP: %n iterations</source>
        <translation>
            <numerusform>ICP：%n 次迭代</numerusform>
        </translation>
    </message>
    <message>
        <source>Rotation: %1°</source>
        <translation>旋转：%1°</translation>
    </message>
    <message>
        <source>Translation: %1 mm</source>
        <translation>平移：%1 毫米</translation>
    </message>
    <message>
        <source>Scale: %1</source>
        <translation>比例：%1</translation>
    </message>
    <message>
        <source>%1, converged</source>
        <translation>%1，已收敛</translation>
    </message>
    <message>
        <source>%1, not converged</source>
        <translation>%1，未收敛</translation>
    </message>
    <message>
        <source>Pairs kept: %1 %</source>
        <translation>保留的点对：%1%</translation>
    </message>
    <message>
        <source>RMS point-to-plane: %1</source>
        <translation>点到平面均方根：%1</translation>
    </message>
</context>
<context>
    <name>HausdorffPickPage</name>
    <message>
        <source>Meshes to compare</source>
        <translation>要比较的网格</translation>
    </message>
    <message>
        <source>The distance is measured from the samples of the mesh (A) to the surface of the reference (B), and back.</source>
        <translation>距离从网格 (A) 的采样点测到参考模型 (B) 的表面，并反向测量。</translation>
    </message>
    <message>
        <source>Meshes</source>
        <translation>网格</translation>
    </message>
    <message>
        <source>Open reference file…</source>
        <translation>打开参考文件…</translation>
    </message>
    <message>
        <source>Mesh (A, sampled):</source>
        <translation>网格（A，采样）：</translation>
    </message>
    <message>
        <source>Reference (B):</source>
        <translation>参考（B）：</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>米</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>厘米</translation>
    </message>
    <message>
        <source>inches</source>
        <translation>英寸</translation>
    </message>
    <message>
        <source>Coordinates are in:</source>
        <translation>坐标单位：</translation>
    </message>
    <message>
        <source>Sampling (as MeshLab&apos;s Hausdorff filter)</source>
        <translation>采样（与 MeshLab 的 Hausdorff 滤镜相同）</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>顶点</translation>
    </message>
    <message>
        <source>Faces (Monte Carlo)</source>
        <translation>面（蒙特卡罗）</translation>
    </message>
    <message>
        <source>Metro (vertices, edges and faces)</source>
        <translation>Metro（顶点、边和面）</translation>
    </message>
    <message>
        <source>Edges</source>
        <translation>边</translation>
    </message>
    <message>
        <source>as many as A has vertices</source>
        <translation>与 A 的顶点数相同</translation>
    </message>
    <message>
        <source>Both directions (A → B and B → A)</source>
        <translation>双向（A → B 和 B → A）</translation>
    </message>
    <message>
        <source>Samples on:</source>
        <translation>采样位置：</translation>
    </message>
    <message>
        <source>Number of samples:</source>
        <translation>采样数：</translation>
    </message>
    <message>
        <source>Open reference</source>
        <translation>打开参考模型</translation>
    </message>
    <message>
        <source>Choose two different meshes.</source>
        <translation>请选择两个不同的网格。</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>正在打开 %1</translation>
    </message>
    <message>
        <source>%1: a point cloud cannot be a reference; choose a mesh</source>
        <translation>%1：点云不能作为参考，请选择网格</translation>
    </message>
    <message>
        <source>file units</source>
        <translation>文件单位</translation>
    </message>
</context>
<context>
    <name>HausdorffResultPage</name>
    <message>
        <source>Distances</source>
        <translation>距离</translation>
    </message>
    <message>
        <source>Blue is close, red is far. Finish adds the coloured mesh and its figures to the document.</source>
        <translation>蓝色表示近，红色表示远。“完成”会把着色网格及其数据加入文档。</translation>
    </message>
    <message>
        <source>Compute again</source>
        <translation>重新计算</translation>
    </message>
    <message>
        <source>Export report…</source>
        <translation>导出报告…</translation>
    </message>
    <message>
        <source>Export comparison report</source>
        <translation>导出比较报告</translation>
    </message>
    <message>
        <source>JSON report (*.json);;CSV table (*.csv)</source>
        <translation>JSON 报告 (*.json);;CSV 表格 (*.csv)</translation>
    </message>
    <message>
        <source>The comparison failed: %1</source>
        <translation>比较失败：%1</translation>
    </message>
    <message>
        <source>Cancelled. Press Compute again to restart.</source>
        <translation>已取消。按“重新计算”重新开始。</translation>
    </message>
    <message>
        <source>Measuring distances…</source>
        <translation>正在测量距离…</translation>
    </message>
    <message>
        <source>Comparing</source>
        <translation>正在比较</translation>
    </message>
    <message>
        <source>Direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <source>%1: cannot be written (%2)</source>
        <translation>%1：无法写入（%2）</translation>
    </message>
    <message>
        <source>Comparison report written to %1</source>
        <translation>比较报告已写入 %1</translation>
    </message>
    <message>
        <source>Min (%1)</source>
        <translation>最小 (%1)</translation>
    </message>
    <message>
        <source>Max (%1)</source>
        <translation>最大 (%1)</translation>
    </message>
    <message>
        <source>Mean (%1)</source>
        <translation>平均 (%1)</translation>
    </message>
    <message>
        <source>RMS (%1)</source>
        <translation>均方根 (%1)</translation>
    </message>
    <message>
        <source>Hausdorff distance</source>
        <translation>豪斯多夫距离</translation>
    </message>
    <message>
        <source>Hausdorff, % of A&apos;s diagonal</source>
        <translation>豪斯多夫距离占 A 对角线的百分比</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1%</translation>
    </message>
    <message>
        <source>%1 samples on A, %2 on B; %3 ignored. Colour range %4 to %5.</source>
        <translation>A 上 %1 个样本，B 上 %2 个；忽略 %3 个。颜色范围 %4 至 %5。</translation>
    </message>
    <message numerus="yes">
        <source>%n sample beyond the colour range (the last bar).</source>
        <translation>
            <numerusform>%n 个样本超出颜色范围（最后一根柱）。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n samples beyond the colour range (the last bar).</source>
        <translation>
            <numerusform>%n 个样本超出颜色范围（最后一根柱）。</numerusform>
        </translation>
    </message>
    <message>
        <source>&lt; %1 %</source>
        <translation>&lt; %1%</translation>
    </message>
    <message>
        <source>Hausdorff, every point (to 0.01 mm)</source>
        <translation>豪斯多夫距离，全部点（精确到 0.01 mm）</translation>
    </message>
    <message>
        <source>The largest distance over every point of the surfaces, searched to 0.01 mm. The samples&apos; maximum above can only fall short of it.</source>
        <translation>曲面上所有点的最大距离，搜索精度 0.01 mm。上面的采样最大值只会小于或等于它。</translation>
    </message>
</context>
<context>
    <name>HausdorffWizard</name>
    <message>
        <source>Hausdorff comparison</source>
        <translation>Hausdorff 比较</translation>
    </message>
    <message>
        <source>%1 vs %2</source>
        <translation>%1 对比 %2</translation>
    </message>
    <message>
        <source>Comparison %1: Hausdorff %2 mm</source>
        <translation>比较 %1：Hausdorff %2 毫米</translation>
    </message>
</context>
<context>
    <name>HeadCropEditPage</name>
    <message>
        <source>Adjust the selection</source>
        <translation>调整选区</translation>
    </message>
    <message>
        <source>The kept part is in colour, the rest is faded. Move the plane or the prism; the crop follows.</source>
        <translation>保留部分为彩色，其余部分变淡。移动平面或棱柱，裁剪随之更新。</translation>
    </message>
    <message>
        <source>Plane</source>
        <translation>平面</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Height along the normal:</source>
        <translation>沿法线的高度：</translation>
    </message>
    <message>
        <source>Tilt about x:</source>
        <translation>绕 x 轴倾斜：</translation>
    </message>
    <message>
        <source>Tilt about y:</source>
        <translation>绕 y 轴倾斜：</translation>
    </message>
    <message>
        <source>Prism</source>
        <translation>棱柱</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>Top:</source>
        <translation>顶部：</translation>
    </message>
    <message>
        <source>Polygon size:</source>
        <translation>多边形大小：</translation>
    </message>
    <message>
        <source>Polygon shift x:</source>
        <translation>多边形 x 向平移：</translation>
    </message>
    <message>
        <source>Polygon shift y:</source>
        <translation>多边形 y 向平移：</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <source>Reset</source>
        <translation>重置</translation>
    </message>
    <message>
        <source>Result in the plane frame (z up, plane at z = 0)</source>
        <translation>结果位于平面坐标系（z 向上，平面在 z = 0）</translation>
    </message>
    <message>
        <source>Nothing to keep: %1</source>
        <translation>没有可保留的部分：%1</translation>
    </message>
    <message>
        <source>Reset the selection</source>
        <translation>重置选区</translation>
    </message>
    <message>
        <source>Cropping</source>
        <translation>正在裁剪</translation>
    </message>
    <message>
        <source>Height above the plane (below it when negative)</source>
        <translation>平面以上的高度（负值表示在平面以下）</translation>
    </message>
    <message>
        <source>Bottom:</source>
        <translation>底部：</translation>
    </message>
    <message numerus="yes">
        <source>%n piece</source>
        <translation>
            <numerusform>%n 块</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n pieces</source>
        <translation>
            <numerusform>%n 块</numerusform>
        </translation>
    </message>
    <message>
        <source>Kept %1 of %2 triangles (%3 in the prism, %4); area %5 cm².</source>
        <translation>保留 %1 / %2 个三角形（棱柱内 %3 个，%4）；面积 %5 平方厘米。</translation>
    </message>
</context>
<context>
    <name>HeadCropSourcePage</name>
    <message>
        <source>Reconstruction and algorithm</source>
        <translation>重建与算法</translation>
    </message>
    <message>
        <source>The selection finds the support plane (a table) or the crown (a seated person) and keeps the prism above or below it.</source>
        <translation>选区算法会找到支撑平面（桌子）或头顶（坐着的人），并保留其上方或下方的棱柱。</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>输入</translation>
    </message>
    <message>
        <source> m</source>
        <translation> 米</translation>
    </message>
    <message>
        <source>Mesh to crop:</source>
        <translation>要裁剪的网格：</translation>
    </message>
    <message>
        <source>Camera poses:</source>
        <translation>相机位姿：</translation>
    </message>
    <message>
        <source>Algorithm</source>
        <translation>算法</translation>
    </message>
    <message>
        <source>Head model on a table (Algorithm 1: support plane and prism)</source>
        <translation>桌上的头部模型（算法 1：支撑平面与棱柱）</translation>
    </message>
    <message>
        <source>Seated person (Algorithm 2: crown plane and bust depth)</source>
        <translation>坐着的人（算法 2：头顶平面与半身深度）</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <source>The automatic selection failed: %1</source>
        <translation>自动选区失败：%1</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>Assumed: a 1 m circle round the mesh</source>
        <translation>假定：绕网格一周、半径 1 米的圆</translation>
    </message>
    <message>
        <source>Session %1</source>
        <translation>会话 %1</translation>
    </message>
    <message>
        <source>Finding the selection…</source>
        <translation>正在寻找选区…</translation>
    </message>
    <message>
        <source>Automatic selection</source>
        <translation>自动选区</translation>
    </message>
    <message>
        <source>Selection found (%1 support points).</source>
        <translation>已找到选区（%1 个支撑点）。</translation>
    </message>
    <message>
        <source>Assumed camera height above the mesh&apos;s top:</source>
        <translation>假定相机高于网格顶部的高度：</translation>
    </message>
    <message>
        <source>Bust depth below the crown:</source>
        <translation>头顶以下的胸像深度：</translation>
    </message>
    <message>
        <source>How far down from the crown the seated person&apos;s bust is kept</source>
        <translation>从头顶向下保留坐姿人物胸像的深度</translation>
    </message>
</context>
<context>
    <name>HeadCropWizard</name>
    <message>
        <source>Head crop</source>
        <translation>头部裁剪</translation>
    </message>
    <message>
        <source>%1 (head)</source>
        <translation>%1（头部）</translation>
    </message>
    <message>
        <source>Selection recorded in %1</source>
        <translation>选区已记录到 %1</translation>
    </message>
    <message>
        <source>Head cropped: %1 triangles kept</source>
        <translation>头部已裁剪：保留 %1 个三角形</translation>
    </message>
</context>
<context>
    <name>HistogramWidget</name>
    <message>
        <source>Distance histogram (A → B), samples per bin</source>
        <translation>距离直方图（A → B），每个区间的采样数</translation>
    </message>
    <message>
        <source>No data yet</source>
        <translation>暂无数据</translation>
    </message>
    <message numerus="yes">
        <source>%n sample beyond %1 (the last bar)</source>
        <translation>
            <numerusform>超出 %1 的样本 %n 个（最后一根柱）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n samples beyond %1 (the last bar)</source>
        <translation>
            <numerusform>超出 %1 的样本 %n 个（最后一根柱）</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>Languages</name>
    <message>
        <source>French</source>
        <translation>法语</translation>
    </message>
    <message>
        <source>Simplified Chinese</source>
        <translation>简体中文</translation>
    </message>
    <message>
        <source>English</source>
        <translation>英语</translation>
    </message>
</context>
<context>
    <name>LayerPanel</name>
    <message>
        <source>Layer</source>
        <translation>图层</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Rename</source>
        <translation>重命名</translation>
    </message>
    <message>
        <source>Colour…</source>
        <translation>颜色…</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
</context>
<context>
    <name>LiveScanRunPage</name>
    <message>
        <source>Scanning</source>
        <translation>正在扫描</translation>
    </message>
    <message>
        <source>Left: the depth image. Right: the model as fused so far, seen from the camera.</source>
        <translation>左：深度图像。右：目前已融合的模型（从相机视角）。</translation>
    </message>
    <message>
        <source>Depth</source>
        <translation>深度</translation>
    </message>
    <message>
        <source>Model (raycast)</source>
        <translation>模型（光线投射）</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Stop and build the mesh</source>
        <translation>停止并生成网格</translation>
    </message>
    <message>
        <source>The scan failed: %1</source>
        <translation>扫描失败：%1</translation>
    </message>
    <message>
        <source>Scan cancelled; nothing kept.</source>
        <translation>扫描已取消；未保留任何内容。</translation>
    </message>
    <message>
        <source>Press Start.</source>
        <translation>请按“开始”。</translation>
    </message>
    <message>
        <source>Preparing the simulator…</source>
        <translation>正在准备模拟器…</translation>
    </message>
    <message>
        <source>Tracking: good</source>
        <translation>跟踪：良好</translation>
    </message>
    <message>
        <source>Tracking: LOST</source>
        <translation>跟踪：丢失</translation>
    </message>
    <message>
        <source>Tracking: recovered</source>
        <translation>跟踪：已恢复</translation>
    </message>
    <message>
        <source>Frame rejected</source>
        <translation>帧被拒绝</translation>
    </message>
    <message>
        <source>Loop covered: %p%</source>
        <translation>已覆盖一圈的 %p%</translation>
    </message>
    <message>
        <source>Building the mesh…</source>
        <translation>正在构建网格…</translation>
    </message>
    <message numerus="yes">
        <source>Done: %n frame(s) fused, mesh of %1 triangles. Finish adds it to the document.</source>
        <translation>
            <numerusform>完成：已融合 %n 帧，网格含 %1 个三角形。“完成”会把它加入文档。</numerusform>
        </translation>
    </message>
    <message>
        <source>Frame %1 of %2 · %3 frames/s</source>
        <translation>第 %1 / %2 帧 · %3 帧/秒</translation>
    </message>
    <message>
        <source>Simulator truth (not used by the scan): camera position error so far %1 mm RMS.</source>
        <translation>模拟器真值（扫描未使用）：迄今相机位置误差 %1 毫米（均方根）。</translation>
    </message>
    <message>
        <source>Scan again</source>
        <translation>重新扫描</translation>
    </message>
</context>
<context>
    <name>LiveScanSetupPage</name>
    <message>
        <source>Camera and reconstruction</source>
        <translation>相机与重建</translation>
    </message>
    <message>
        <source>The robot carries the camera once round the subject; the frames are fused as they arrive.</source>
        <translation>机器人带着相机绕对象一周；各帧到达时即被融合。</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <source>Simulated Kinect v2: head model on a table</source>
        <translation>模拟 Kinect v2：桌上的头部模型</translation>
    </message>
    <message>
        <source>Simulated Kinect v2: seated person</source>
        <translation>模拟 Kinect v2：坐着的人</translation>
    </message>
    <message>
        <source>Depth camera:</source>
        <translation>深度相机：</translation>
    </message>
    <message>
        <source>Frames over the loop:</source>
        <translation>环路帧数：</translation>
    </message>
    <message>
        <source>Live Kinect v2 cameras appear here once the Device check finds one.</source>
        <translation>设备检查发现真实的 Kinect v2 后，它会出现在这里。</translation>
    </message>
    <message>
        <source>Reconstruction (KinectFusion)</source>
        <translation>重建（KinectFusion）</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <source>Volume (voxels per side):</source>
        <translation>体积（每边体素数）：</translation>
    </message>
    <message>
        <source>Voxel size:</source>
        <translation>体素大小：</translation>
    </message>
    <message>
        <source>Weight of the ICP pose (the rest: IMU and odometry):</source>
        <translation>ICP 位姿权重（其余：IMU 与里程计）：</translation>
    </message>
</context>
<context>
    <name>LiveScanWizard</name>
    <message>
        <source>Live scan</source>
        <translation>实时扫描</translation>
    </message>
    <message>
        <source>Scan (%1 frames)</source>
        <translation>扫描（%1 帧）</translation>
    </message>
    <message>
        <source>Scan added: %1 triangles</source>
        <translation>已添加扫描：%1 个三角形</translation>
    </message>
</context>
<context>
    <name>Log</name>
    <message>
        <source>info</source>
        <translation>信息</translation>
    </message>
    <message>
        <source>warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <source>%1 %2: %3</source>
        <extracomment>A log line: time, level, message (&quot;14:02:11 info: Saved bust&quot;).</extracomment>
        <translation>%1 %2：%3</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>Started: %1</source>
        <translation>已开始：%1</translation>
    </message>
    <message>
        <source>Done: %1</source>
        <translation>已完成：%1</translation>
    </message>
    <message>
        <source>Cancelled: %1 (the document is unchanged)</source>
        <translation>已取消：%1（文档未改变）</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <source>headscan studio ready. Open a mesh (Ctrl+O), drop files here, or build the procedural bust (Ctrl+B).</source>
        <translation>headscan studio 已就绪。打开网格（Ctrl+O）、将文件拖到此处，或生成程序化半身像（Ctrl+B）。</translation>
    </message>
    <message>
        <source>Rename layer</source>
        <translation>重命名图层</translation>
    </message>
    <message>
        <source>Name:</source>
        <translation>名称：</translation>
    </message>
    <message>
        <source>headscan studio</source>
        <translation>headscan studio</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open a mesh or point cloud (PLY, OBJ, STL, OFF, PCD)</source>
        <translation>打开网格或点云（PLY、OBJ、STL、OFF、PCD）</translation>
    </message>
    <message>
        <source>Open &amp;Session…</source>
        <translation>打开会话(&amp;S)…</translation>
    </message>
    <message>
        <source>Open a scanning session or a TUM RGB-D sequence</source>
        <translation>打开扫描会话或 TUM RGB-D 序列</translation>
    </message>
    <message>
        <source>&amp;Save Layer As…</source>
        <translation>图层另存为(&amp;S)…</translation>
    </message>
    <message>
        <source>Save the current layer (PLY, STL, OBJ, OFF)</source>
        <translation>保存当前图层（PLY、STL、OBJ、OFF）</translation>
    </message>
    <message>
        <source>Save Screens&amp;hot…</source>
        <translation>保存截图(&amp;H)…</translation>
    </message>
    <message>
        <source>Save the 3D view as a PNG image</source>
        <translation>将三维视图保存为 PNG 图像</translation>
    </message>
    <message>
        <source>New Procedural &amp;Bust</source>
        <translation>新建程序化半身像(&amp;B)</translation>
    </message>
    <message>
        <source>Build the built-in head-and-shoulders subject</source>
        <translation>生成内置的头肩模型</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>Clear List</source>
        <translation>清除列表</translation>
    </message>
    <message>
        <source>&amp;Rename Layer…</source>
        <translation>重命名图层(&amp;R)…</translation>
    </message>
    <message>
        <source>Layer &amp;Colour…</source>
        <translation>图层颜色(&amp;C)…</translation>
    </message>
    <message>
        <source>Show/&amp;Hide Layer</source>
        <translation>显示/隐藏图层(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Delete Layer</source>
        <translation>删除图层(&amp;D)</translation>
    </message>
    <message>
        <source>&amp;Reset View</source>
        <translation>重置视图(&amp;R)</translation>
    </message>
    <message>
        <source>Fit everything in the view (Home)</source>
        <translation>使所有内容适合视图（Home）</translation>
    </message>
    <message>
        <source>&amp;Front</source>
        <translation>前视(&amp;F)</translation>
    </message>
    <message>
        <source>Look at the face (Ctrl+1)</source>
        <translation>看向面部（Ctrl+1）</translation>
    </message>
    <message>
        <source>&amp;Left</source>
        <translation>左视(&amp;L)</translation>
    </message>
    <message>
        <source>Look from the subject&apos;s left (Ctrl+2)</source>
        <translation>从对象左侧观看（Ctrl+2）</translation>
    </message>
    <message>
        <source>R&amp;ight</source>
        <translation>右视(&amp;I)</translation>
    </message>
    <message>
        <source>Look from the subject&apos;s right (Ctrl+3)</source>
        <translation>从对象右侧观看（Ctrl+3）</translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation>后视(&amp;B)</translation>
    </message>
    <message>
        <source>Look at the back of the head (Ctrl+4)</source>
        <translation>看向后脑（Ctrl+4）</translation>
    </message>
    <message>
        <source>&amp;Top</source>
        <translation>俯视(&amp;T)</translation>
    </message>
    <message>
        <source>Look down on the crown (Ctrl+5)</source>
        <translation>俯视头顶（Ctrl+5）</translation>
    </message>
    <message>
        <source>&amp;Measure Distance</source>
        <translation>测量距离(&amp;M)</translation>
    </message>
    <message>
        <source>Click two points to measure the distance between them (M)</source>
        <translation>点击两点以测量其间距离（M）</translation>
    </message>
    <message>
        <source>&amp;Cancel Running Task</source>
        <translation>取消正在运行的任务(&amp;C)</translation>
    </message>
    <message>
        <source>Stop the running task; the document stays as it was (Esc)</source>
        <translation>停止正在运行的任务；文档保持原样（Esc）</translation>
    </message>
    <message>
        <source>&amp;Device Check…</source>
        <translation>设备检查(&amp;D)…</translation>
    </message>
    <message>
        <source>List and test the attached devices</source>
        <translation>列出并测试已连接的设备</translation>
    </message>
    <message>
        <source>&amp;Robot Loop…</source>
        <translation>机器人环路(&amp;R)…</translation>
    </message>
    <message>
        <source>Drive the robot round the subject</source>
        <translation>驱动机器人绕对象行驶</translation>
    </message>
    <message>
        <source>&amp;Live Scan…</source>
        <translation>实时扫描(&amp;L)…</translation>
    </message>
    <message>
        <source>Scan the subject (on the simulator or a live camera)</source>
        <translation>扫描对象（模拟器或真实相机）</translation>
    </message>
    <message>
        <source>&amp;Head Crop…</source>
        <translation>头部裁剪(&amp;H)…</translation>
    </message>
    <message>
        <source>Cut the head or bust out of a reconstruction</source>
        <translation>从重建结果中裁出头部或半身</translation>
    </message>
    <message>
        <source>&amp;Scale to Printer…</source>
        <translation>按打印机缩放(&amp;S)…</translation>
    </message>
    <message>
        <source>Scale, close and export the model for a printer</source>
        <translation>为打印机缩放、封闭并导出模型</translation>
    </message>
    <message>
        <source>Hausdorff &amp;Comparison…</source>
        <translation>Hausdorff 比较(&amp;C)…</translation>
    </message>
    <message>
        <source>Compare a mesh with a reference scan</source>
        <translation>将网格与参考扫描进行比较</translation>
    </message>
    <message>
        <source>&amp;Printer Hosts…</source>
        <translation>打印主机(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;About headscan studio</source>
        <translation>关于 headscan studio(&amp;A)</translation>
    </message>
    <message>
        <source>Undo (Ctrl+Z)</source>
        <translation>撤销（Ctrl+Z）</translation>
    </message>
    <message>
        <source>Redo (Ctrl+Shift+Z)</source>
        <translation>重做（Ctrl+Shift+Z）</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>编辑(&amp;E)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>Main toolbar</source>
        <translation>主工具栏</translation>
    </message>
    <message>
        <source>Layers</source>
        <translation>图层</translation>
    </message>
    <message>
        <source>Properties</source>
        <translation>属性</translation>
    </message>
    <message>
        <source>History</source>
        <translation>历史</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>&lt;empty&gt;</source>
        <translation>&lt;空&gt;</translation>
    </message>
    <message>
        <source>Left drag: orbit · middle drag: pan · wheel: zoom · M: measure</source>
        <translation>左键拖动：旋转 · 中键拖动：平移 · 滚轮：缩放 · M：测量</translation>
    </message>
    <message>
        <source>No translation found for %1.</source>
        <translation>未找到 %1 的翻译。</translation>
    </message>
    <message>
        <source>Language: %1</source>
        <translation>语言：%1</translation>
    </message>
    <message>
        <source>Opening session %1</source>
        <translation>正在打开会话 %1</translation>
    </message>
    <message>
        <source>Session %1 opened</source>
        <translation>会话 %1 已打开</translation>
    </message>
    <message>
        <source>%1: not a format headscan reads (PLY, OBJ, STL, OFF, PCD)</source>
        <translation>%1：headscan 无法读取此格式（PLY、OBJ、STL、OFF、PCD）</translation>
    </message>
    <message>
        <source>Opening %1</source>
        <translation>正在打开 %1</translation>
    </message>
    <message>
        <source>file units</source>
        <translation>文件单位</translation>
    </message>
    <message>
        <source>Saved %1 to %2</source>
        <translation>已将 %1 保存到 %2</translation>
    </message>
    <message>
        <source>Building the procedural bust</source>
        <translation>正在生成程序化半身像</translation>
    </message>
    <message>
        <source>Procedural bust</source>
        <translation>程序化半身像</translation>
    </message>
    <message>
        <source>%1: the screenshot could not be written</source>
        <translation>%1：无法写入截图</translation>
    </message>
    <message>
        <source>Screenshot saved to %1</source>
        <translation>截图已保存到 %1</translation>
    </message>
    <message>
        <source>Open meshes or point clouds</source>
        <translation>打开网格或点云</translation>
    </message>
    <message>
        <source>Open session folder</source>
        <translation>打开会话文件夹</translation>
    </message>
    <message>
        <source>Save layer</source>
        <translation>保存图层</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>保存截图</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Layer colour</source>
        <translation>图层颜色</translation>
    </message>
    <message>
        <source>Printer hosts</source>
        <translation>打印主机</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Address</source>
        <translation>地址</translation>
    </message>
    <message>
        <source>API key</source>
        <translation>API 密钥</translation>
    </message>
    <message>
        <source>stored</source>
        <translation>已保存</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>leave empty to keep the stored key</source>
        <translation>留空以保留已保存的密钥</translation>
    </message>
    <message>
        <source>Address:</source>
        <translation>地址：</translation>
    </message>
    <message>
        <source>API key:</source>
        <translation>API 密钥：</translation>
    </message>
    <message>
        <source>Add or update</source>
        <translation>添加或更新</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>About headscan studio</source>
        <translation>关于 headscan studio</translation>
    </message>
    <message>
        <source>&lt;h3&gt;headscan studio %1&lt;/h3&gt;&lt;p&gt;Scan a head with a depth camera carried round it by a robot, fuse, crop, scale to a printer and compare with a reference scan.&lt;/p&gt;&lt;p&gt;After Zhang, Han, Dong and El Saddik, &lt;i&gt;Development of an Automatic 3D Human Head Scanning-Printing System&lt;/i&gt;.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;headscan studio %1&lt;/h3&gt;&lt;p&gt;由机器人携带深度相机绕头部扫描，融合、裁剪、按打印机缩放，并与参考扫描比较。&lt;/p&gt;&lt;p&gt;依据 Zhang、Han、Dong 与 El Saddik 的论文 &lt;i&gt;Development of an Automatic 3D Human Head Scanning-Printing System&lt;/i&gt;。&lt;/p&gt;</translation>
    </message>
    <message>
        <source>&amp;Undo %1</source>
        <translation>撤销(&amp;U) %1</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>撤销(&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Redo %1</source>
        <translation>重做(&amp;R) %1</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>重做(&amp;R)</translation>
    </message>
    <message>
        <source>There is no wizard named %1.</source>
        <translation>没有名为 %1 的向导。</translation>
    </message>
    <message>
        <source>%1 failed (details in the log)</source>
        <translation>%1 失败（详情见日志）</translation>
    </message>
</context>
<context>
    <name>PathPlot</name>
    <message>
        <source>grid %1 m</source>
        <translation>网格 %1 米</translation>
    </message>
</context>
<context>
    <name>PropertiesPanel</name>
    <message>
        <source>not closed</source>
        <translation>未闭合</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 毫米</translation>
    </message>
    <message>
        <source>No layer selected.</source>
        <translation>未选择图层。</translation>
    </message>
    <message>
        <source>Colour…</source>
        <translation>颜色…</translation>
    </message>
    <message>
        <source>Area</source>
        <translation>面积</translation>
    </message>
    <message>
        <source>%1 cm²</source>
        <translation>%1 平方厘米</translation>
    </message>
    <message>
        <source>Volume</source>
        <translation>体积</translation>
    </message>
    <message>
        <source>%1 cm³</source>
        <translation>%1 立方厘米</translation>
    </message>
    <message>
        <source>Components</source>
        <translation>连通分量</translation>
    </message>
    <message>
        <source>Watertight</source>
        <translation>水密</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>no</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Boundary edges</source>
        <translation>边界边</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>类型</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>来源</translation>
    </message>
    <message>
        <source>Units</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>米</translation>
    </message>
    <message>
        <source>Vertices</source>
        <translation>顶点</translation>
    </message>
    <message>
        <source>Triangles</source>
        <translation>三角形</translation>
    </message>
    <message>
        <source>Points</source>
        <translation>点</translation>
    </message>
    <message>
        <source>Size (x × y × z)</source>
        <translation>尺寸（x × y × z）</translation>
    </message>
    <message>
        <source>Reference</source>
        <translation>参考</translation>
    </message>
    <message>
        <source>Hausdorff distance</source>
        <translation>Hausdorff 距离</translation>
    </message>
    <message>
        <source>computing…</source>
        <translation>计算中…</translation>
    </message>
    <message>
        <source>Mean (A → B)</source>
        <translation>平均（A → B）</translation>
    </message>
    <message>
        <source>RMS (A → B)</source>
        <translation>均方根（A → B）</translation>
    </message>
    <message>
        <source>%1 × %2 × %3 mm</source>
        <translation>%1 × %2 × %3 毫米</translation>
    </message>
    <message>
        <source>Hausdorff, every point</source>
        <translation>豪斯多夫距离，全部点</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>Add layer &quot;%1&quot;</source>
        <translation>添加图层“%1”</translation>
    </message>
    <message>
        <source>Delete layer &quot;%1&quot;</source>
        <translation>删除图层“%1”</translation>
    </message>
    <message>
        <source>Show &quot;%1&quot;</source>
        <translation>显示“%1”</translation>
    </message>
    <message>
        <source>Hide &quot;%1&quot;</source>
        <translation>隐藏“%1”</translation>
    </message>
    <message>
        <source>Colour of &quot;%1&quot;</source>
        <translation>“%1”的颜色</translation>
    </message>
    <message>
        <source>Rename &quot;%1&quot; to &quot;%2&quot;</source>
        <translation>将“%1”重命名为“%2”</translation>
    </message>
</context>
<context>
    <name>QWizard</name>
    <message>
        <source>&lt; &amp;Back</source>
        <translation>&lt; 上一步(&amp;B)</translation>
    </message>
    <message>
        <source>&amp;Next &gt;</source>
        <translation>下一步(&amp;N) &gt;</translation>
    </message>
    <message>
        <source>Commit</source>
        <translation>提交</translation>
    </message>
    <message>
        <source>&amp;Finish</source>
        <translation>完成(&amp;F)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
</context>
<context>
    <name>RobotLoopRunPage</name>
    <message>
        <source>Driving the loop</source>
        <translation>正在行驶环路</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>紧急停止</translation>
    </message>
    <message>
        <source>The robot could not start: %1</source>
        <translation>机器人无法启动：%1</translation>
    </message>
    <message>
        <source>Loop open</source>
        <translation>环路未闭合</translation>
    </message>
    <message>
        <source>Starting the robot</source>
        <translation>正在启动机器人</translation>
    </message>
    <message>
        <source>Robot emergency stop at %1 s</source>
        <translation>机器人在 %1 秒时紧急停止</translation>
    </message>
    <message>
        <source>true path (simulator)</source>
        <translation>真实路径（模拟器）</translation>
    </message>
    <message>
        <source>odometry</source>
        <translation>里程计</translation>
    </message>
    <message>
        <source>Loop open: %1° of 360° turned</source>
        <translation>环路未闭合：已转 %1°（共 360°）</translation>
    </message>
    <message>
        <source>Blue: odometry from the encoders. Orange: the hardware pose (IMU attitude and odometry distance) the reconstruction uses. Grey band: the simulator&apos;s true path.</source>
        <translation>蓝色：编码器里程计。橙色：重建所用的硬件位姿（IMU 姿态加里程计距离）。灰色带：模拟器的真实路径。</translation>
    </message>
    <message>
        <source>Press Start. One loop takes %1 s.</source>
        <translation>请按「开始」。一圈需要 %1 秒。</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Drive the loop again</source>
        <translation>再跑一圈</translation>
    </message>
    <message>
        <source>Starting the robot…</source>
        <translation>正在启动机器人…</translation>
    </message>
    <message>
        <source>Loop closed after %1 s, %2 cm from the start by odometry</source>
        <translation>%1 秒后环路闭合，按里程计距起点 %2 厘米</translation>
    </message>
    <message>
        <source>IMU + odometry (hardware pose)</source>
        <translation>IMU + 里程计（硬件位姿）</translation>
    </message>
    <message>
        <source>Loop closed: %1° turned in %2 s; the robot stopped %3 cm from its start.</source>
        <translation>环路闭合：%2 秒内转过 %1°；机器人停在距起点 %3 厘米处。</translation>
    </message>
    <message>
        <source>Planned loop: %1 s; driven: %2 s (the wheels slip a little on the floor).</source>
        <translation>计划一圈：%1 秒；实际：%2 秒（车轮在地面上略有打滑）。</translation>
    </message>
    <message>
        <source>Stopped.</source>
        <translation>已停止。</translation>
    </message>
    <message>
        <source>t = %1 s of the %2 s loop</source>
        <translation>t = %1 秒（一圈 %2 秒）</translation>
    </message>
    <message>
        <source>Simulator truth (a real robot does not know it): odometry %1 cm off, IMU + odometry %2 cm off.</source>
        <translation>模拟器真值（真实机器人无从得知）：里程计偏差 %1 厘米，IMU + 里程计偏差 %2 厘米。</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: motors off. This run cannot be finished: Cancel closes the wizard and resets the robot.</source>
        <translation>紧急停止：电机已关闭。本次运行无法完成：点击“取消”关闭向导并复位机器人。</translation>
    </message>
</context>
<context>
    <name>RobotLoopSetupPage</name>
    <message>
        <source>Robot and loop</source>
        <translation>机器人与环路</translation>
    </message>
    <message>
        <source>The wheels turn at constant, different speeds, so the robot drives a circle round the subject.</source>
        <translation>两轮以不同的恒定速度转动，使机器人绕对象画圆。</translation>
    </message>
    <message>
        <source>Loop</source>
        <translation>环路</translation>
    </message>
    <message>
        <source> m</source>
        <translation> 米</translation>
    </message>
    <message>
        <source> rpm</source>
        <translation> 转/分</translation>
    </message>
    <message>
        <source>Circle radius:</source>
        <translation>圆半径：</translation>
    </message>
    <message>
        <source>Left (inner) wheel:</source>
        <translation>左（内侧）轮：</translation>
    </message>
    <message>
        <source>Right (outer) wheel:</source>
        <translation>右（外侧）轮：</translation>
    </message>
    <message>
        <source>Sensor height:</source>
        <translation>传感器高度：</translation>
    </message>
    <message>
        <source>The outer (right) wheel must turn faster than the inner one, or the robot does not circle.</source>
        <translation>外侧（右）轮必须比内侧轮转得快，否则机器人无法绕圈。</translation>
    </message>
    <message>
        <source>Axle track for this radius: %1 mm. One loop takes %2 s (%3 m driven); the encoders give %4 ticks per wheel turn, %5 mm of floor per tick.</source>
        <translation>该半径所需轮距：%1 毫米。一圈用时 %2 秒（行驶 %3 米）；编码器每转 %4 个脉冲，每个脉冲对应地面 %5 毫米。</translation>
    </message>
</context>
<context>
    <name>RobotLoopWizard</name>
    <message>
        <source>Robot loop</source>
        <translation>机器人环路</translation>
    </message>
</context>
<context>
    <name>ScaleExportPage</name>
    <message>
        <source>Printable file</source>
        <translation>可打印文件</translation>
    </message>
    <message>
        <source>The shell is closed and given a flat base, then written as an STL in millimetres.</source>
        <translation>外壳被封闭并加上平底，然后以毫米为单位写成 STL。</translation>
    </message>
    <message>
        <source>STL file</source>
        <translation>STL 文件</translation>
    </message>
    <message>
        <source>Browse…</source>
        <translation>浏览…</translation>
    </message>
    <message>
        <source>Make printable and write STL</source>
        <translation>生成可打印模型并写入 STL</translation>
    </message>
    <message>
        <source>Slice and send</source>
        <translation>切片并发送</translation>
    </message>
    <message>
        <source>Slice (PrusaSlicer)</source>
        <translation>切片（PrusaSlicer）</translation>
    </message>
    <message>
        <source>Send to printer host</source>
        <translation>发送到打印主机</translation>
    </message>
    <message>
        <source>Print time:</source>
        <translation>打印时间：</translation>
    </message>
    <message>
        <source>Host:</source>
        <translation>主机：</translation>
    </message>
    <message>
        <source>Write STL</source>
        <translation>写入 STL</translation>
    </message>
    <message>
        <source>STL files (*.stl)</source>
        <translation>STL 文件 (*.stl)</translation>
    </message>
    <message>
        <source>%1 failed: %2</source>
        <translation>%1 失败：%2</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>已取消。</translation>
    </message>
    <message>
        <source>PrusaSlicer is not installed</source>
        <translation>未安装 PrusaSlicer</translation>
    </message>
    <message>
        <source>slice to estimate</source>
        <translation>切片后估算</translation>
    </message>
    <message>
        <source>Building the printable shell…</source>
        <translation>正在生成可打印外壳…</translation>
    </message>
    <message>
        <source>Making the print</source>
        <translation>正在生成打印模型</translation>
    </message>
    <message>
        <source>Slicing</source>
        <translation>正在切片</translation>
    </message>
    <message>
        <source>%1 (%2 layers, %3 g of filament)</source>
        <translation>%1（%2 层，耗材 %3 克）</translation>
    </message>
    <message>
        <source>Sending to %1</source>
        <translation>正在发送到 %1</translation>
    </message>
    <message>
        <source>Sent: %1</source>
        <translation>已发送：%1</translation>
    </message>
    <message>
        <source>No printer host - add one in Settings</source>
        <translation>没有打印主机 - 请在设置中添加</translation>
    </message>
    <message>
        <source>It fits the %1.</source>
        <translation>可以放入 %1 打印机。</translation>
    </message>
    <message>
        <source>It does NOT fit the %1.</source>
        <translation>无法放入 %1 打印机。</translation>
    </message>
    <message>
        <source>Written to %1</source>
        <translation>已写入 %1</translation>
    </message>
    <message>
        <source>%1 written: %2</source>
        <translation>已写入 %1：%2</translation>
    </message>
    <message>
        <source>Printed size (scaled model): %1
%2
The printable shell is measured when it is written.</source>
        <translation>打印尺寸（缩放后的模型）：%1
%2
可打印外壳在写出时测量。</translation>
    </message>
    <message>
        <source>Printed size (printable shell): %1 × %2 × %3 mm, %4&#xa0;triangles.</source>
        <translation>打印尺寸（可打印外壳）：%1 × %2 × %3 毫米，%4&#xa0;个三角形。</translation>
    </message>
</context>
<context>
    <name>ScaleSetupPage</name>
    <message>
        <source>Printer and scale</source>
        <translation>打印机与缩放</translation>
    </message>
    <message>
        <source>Choose the printer and how large the bust is printed. The box is the printer&apos;s build volume.</source>
        <translation>选择打印机以及半身像的打印尺寸。方框为打印机的打印空间。</translation>
    </message>
    <message>
        <source>Model and printer</source>
        <translation>模型与打印机</translation>
    </message>
    <message>
        <source>metres</source>
        <translation>米</translation>
    </message>
    <message>
        <source>millimetres</source>
        <translation>毫米</translation>
    </message>
    <message>
        <source>centimetres</source>
        <translation>厘米</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>模型：</translation>
    </message>
    <message>
        <source>Model units:</source>
        <translation>模型单位：</translation>
    </message>
    <message>
        <source>Printer:</source>
        <translation>打印机：</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation>缩放</translation>
    </message>
    <message>
        <source>Fit the build volume</source>
        <translation>适配打印空间</translation>
    </message>
    <message>
        <source>A given height</source>
        <translation>指定高度</translation>
    </message>
    <message>
        <source>Life size</source>
        <translation>真实尺寸</translation>
    </message>
    <message>
        <source>The paper&apos;s rule (build volume / camera loop)</source>
        <translation>论文中的规则（打印空间 / 相机环路）</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> 毫米</translation>
    </message>
    <message>
        <source> m</source>
        <translation> 米</translation>
    </message>
    <message>
        <source>Rule:</source>
        <translation>规则：</translation>
    </message>
    <message>
        <source>Printed height:</source>
        <translation>打印高度：</translation>
    </message>
    <message>
        <source>Margin in the volume:</source>
        <translation>打印空间内的边距：</translation>
    </message>
    <message>
        <source>Camera loop extent:</source>
        <translation>相机环路范围：</translation>
    </message>
    <message>
        <source>The largest extent of the camera loop in x or y: the paper&apos;s rule scales by the printer&apos;s volume over it.</source>
        <translation>相机环路在 x 或 y 方向上的最大范围：论文的规则按打印机体积与它之比缩放。</translation>
    </message>
    <message>
        <source>Printable shell</source>
        <translation>可打印外壳</translation>
    </message>
    <message>
        <source>solid</source>
        <translation>实心</translation>
    </message>
    <message>
        <source>Hollow, wall thickness:</source>
        <translation>空心，壁厚：</translation>
    </message>
    <message>
        <source>Grid resolution:</source>
        <translation>网格分辨率：</translation>
    </message>
    <message>
        <source>%1 (%2 × %3 × %4 mm)</source>
        <translation>%1（%2 × %3 × %4 毫米）</translation>
    </message>
    <message>
        <source>Choose a model and a printer.</source>
        <translation>请选择模型和打印机。</translation>
    </message>
    <message>
        <source>Too large for this printer: %1</source>
        <translation>对此打印机过大：%1</translation>
    </message>
    <message>
        <source>Printed size (scaled model): %1</source>
        <translation>打印尺寸（缩放后的模型）：%1</translation>
    </message>
    <message>
        <source>The printable shell of the next page is %1 mm lower (its base is cut flat) and within a voxel (%2 mm) of this size otherwise.</source>
        <translation>下一页的可打印外壳低 %1 毫米（底部被切平），其余尺寸与此相差不超过一个体素（%2 毫米）。</translation>
    </message>
</context>
<context>
    <name>ScaleWizard</name>
    <message>
        <source>Scale to printer</source>
        <translation>按打印机缩放</translation>
    </message>
    <message>
        <source>%1 (print, %2)</source>
        <translation>%1（打印，%2）</translation>
    </message>
    <message>
        <source>%1, turned 90°</source>
        <translation>%1，旋转 90°</translation>
    </message>
    <message>
        <source>%1 × %2 × %3 mm</source>
        <translation>%1 × %2 × %3 毫米</translation>
    </message>
    <message>
        <source>Scale: %1</source>
        <translation>比例：%1</translation>
    </message>
</context>
<context>
    <name>TaskStatus</name>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Cancel the running task (Esc)</source>
        <translation>取消正在运行的任务（Esc）</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Cancelling…</source>
        <translation>正在取消…</translation>
    </message>
</context>
<context>
    <name>UsbDevices</name>
    <message>
        <source>no USB bus is visible here (no /dev/bus/usb, e.g. inside a container without a USB pass-through)</source>
        <translation>此处看不到 USB 总线（没有 /dev/bus/usb，例如在未直通 USB 的容器中）</translation>
    </message>
    <message>
        <source>no permission to read /dev/bus/usb (add a udev rule or join the plugdev group)</source>
        <translation>无权读取 /dev/bus/usb（请添加 udev 规则或加入 plugdev 组）</translation>
    </message>
    <message>
        <source>libusb failed with %1</source>
        <translation>libusb 出错：%1</translation>
    </message>
    <message>
        <source>the enumeration failed unexpectedly</source>
        <translation>枚举意外失败</translation>
    </message>
</context>
<context>
    <name>View3D</name>
    <message>
        <source>Click two points on a surface</source>
        <translation>在表面上点击两个点</translation>
    </message>
    <message>
        <source>Click the second point</source>
        <translation>点击第二个点</translation>
    </message>
    <message>
        <source>Distance: %1 mm</source>
        <translation>距离：%1 毫米</translation>
    </message>
    <message>
        <source>Distance: %1 %2</source>
        <translation>距离：%1 %2</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>headscan studio: scan, crop, print, compare.</source>
        <translation>headscan studio：扫描、裁剪、打印、比较。</translation>
    </message>
    <message>
        <source>User interface language (en, fr, zh_CN).</source>
        <translation>界面语言（en、fr、zh_CN）。</translation>
    </message>
    <message>
        <source>Start with the procedural bust.</source>
        <translation>启动时载入程序化半身像。</translation>
    </message>
    <message>
        <source>Meshes, point clouds or session folders to open.</source>
        <translation>要打开的网格、点云或会话文件夹。</translation>
    </message>
    <message>
        <source>Print start-up timestamps (ms since main) on stderr.</source>
        <translation>在 stderr 上输出启动时间戳（自 main 起的毫秒数）。</translation>
    </message>
    <message>
        <source>Quit once the opened layers are drawn (benchmarks).</source>
        <translation>打开的图层绘制完成后退出（性能测试用）。</translation>
    </message>
</context>
</TS>
