"""The hazard detector's parameters, declared once; config/hazard_detector.yaml mirrors them."""
from safety_common.parameters import ParamSpec

NODE_NAME = 'hazard_detector'

PARAMETERS = (
    ParamSpec('environment', 'lunar_habitat',
              'Environment whose hazard table and colour configuration are used '
              '(lunar_habitat or household).', read_only=True),
    ParamSpec('colour_config', '',
              'Path of the colour/rule configuration YAML; empty selects the installed '
              'config/colours_<environment>.yaml.', read_only=True),
    ParamSpec('confirm_window', 3, 'Frames in the k-of-n confirmation window.',
              minimum=1, maximum=30),
    ParamSpec('confirm_k_on', 2, 'Frames of the window that must show a hazard to raise it.',
              minimum=1, maximum=30),
    ParamSpec('confirm_k_off', 0,
              'A raised hazard clears only when at most this many frames of the window show it.',
              minimum=0, maximum=29),
    ParamSpec('use_yolo', True,
              'Run the YOLO detector and fuse it with the colour blobs. With '
              'yolo_model empty and no model installed, colour blobs only; a model that cannot '
              'be loaded makes every assessment DEGRADED (blobs still run).', read_only=True),
    ParamSpec('yolo_model', '',
              'Path of the YOLO ONNX model (with its <name>.json class list beside it); empty '
              'selects the installed models/hazard_yolo.onnx.', read_only=True),
    ParamSpec('yolo_confidence', 0.35,
              'Minimum YOLO class confidence for a detection to count as evidence.',
              minimum=0.01, maximum=0.99, read_only=True),
    ParamSpec('yolo_iou', 0.45, 'IoU above which YOLO boxes of one class are merged (NMS).',
              minimum=0.05, maximum=0.95, read_only=True),
    ParamSpec('yolo_backend', 'auto',
              'Engine of the YOLO forward pass: onnxruntime (one thread; faster here), opencv '
              '(OpenCV DNN), or auto (onnxruntime where installed, else opencv).',
              choices=('auto', 'onnxruntime', 'opencv'), read_only=True),
    ParamSpec('yolo_mode', 'async',
              'async: assess each frame at once from its colour blobs and the YOLO boxes of the '
              'newest frame YOLO has finished (a worker thread runs YOLO on the newest frame); '
              'sync: run YOLO on each frame before assessing it.',
              choices=('async', 'sync'), read_only=True),
    ParamSpec('yolo_max_age', 0.3,
              'async mode: YOLO boxes from a frame stamped more than this many seconds before '
              'the frame being assessed are not used, and the assessment is DEGRADED.',
              minimum=0.05, maximum=2.0, read_only=True),
    ParamSpec('self_model', '',
              "MJCF of the robot and its camera (package://<pkg>/<path> allowed; a whole scene "
              "file will do). With it, each frame checks how much of the colour "
              "configuration's self_occlusion region the robot's own body hides, from the "
              'joint_states, and an assessment with more hidden than the configuration allows is '
              'DEGRADED. Empty: no check.', read_only=True),
    ParamSpec('self_model_camera', '', 'Camera of self_model that takes the images.',
              read_only=True),
    ParamSpec('self_model_bodies', '',
              'Comma-separated bodies of self_model that, with their subtrees, are the robot.',
              read_only=True),
    ParamSpec('second_view_config', '',
              'Colour/rule configuration of a second camera (package://<pkg>/<path> allowed), '
              'whose images arrive on second_camera/image_raw: its confirmed hazards join the '
              "main camera's in every published array, and a second view that is silent or "
              'unusable makes the assessments DEGRADED. Empty: one camera.', read_only=True),
    ParamSpec('second_view_name', 'second_camera',
              'Name of the second camera in status messages and hazard sources.', read_only=True),
    ParamSpec('second_view_max_age', 0.3,
              "The second camera's latest assessment joins a main-camera frame only when their "
              'stamps are at most this many seconds apart; otherwise the assessment is DEGRADED.',
              minimum=0.05, maximum=2.0, read_only=True),
    ParamSpec('joint_state_max_age', 0.5,
              'Joint states older than this many seconds (of the image stamps) do not say where '
              'the robot is: the self-occlusion check cannot run and assessments are DEGRADED.',
              minimum=0.05, maximum=10.0, read_only=True),
    ParamSpec('depth_enabled', True,
              'Assess the depth streams of depth_config\'s cameras (depth intrusion: a person of '
              'any colour in the workspace, unknown objects in the swept volume) and join them to '
              'every colour assessment. false: the colour detectors alone.', read_only=True),
    ParamSpec('depth_config', '',
              'Depth set-up (package://<pkg>/<path> allowed): self model, cameras, zones, swept '
              "volume. Empty selects the installed config/depth_<environment>.yaml. Its first "
              'camera is the main camera (camera/depth/image_rect_raw and camera/depth/camera_info), '
              'each other one <camera>/depth/...', read_only=True),
    ParamSpec('depth_cameras', [''],
              "Cameras of depth_config whose depth is assessed; [''] (or empty): all of them.",
              read_only=True),
    ParamSpec('depth_required', False,
              "true: every camera's depth is expected from the first frame, and an assessment "
              'without it is ERROR. false: a camera\'s depth is expected once its topic has a '
              'publisher or a frame has come (a graph or bag without depth runs the colour '
              'detectors alone); from then on a missing, late or unusable stream is ERROR too.',
              read_only=True),
    ParamSpec('depth_max_age', 0.5,
              "A camera's newest depth result joins a colour frame only when their stamps are at "
              'most this many seconds apart (a stalled or late stream, a depth worker behind, '
              'depth and colour stamps drifting apart); otherwise the assessment is ERROR.',
              minimum=0.05, maximum=5.0, read_only=True),
    ParamSpec('depth_max_invalid_fraction', 0.6,
              'A depth frame with more than this share of its pixels invalid (NaN, 0 or '
              'non-finite: a covered, blinded or failing sensor) is unusable, and the assessment '
              "ERROR. The simulator's cameras lose 5-10 % of their pixels.",
              minimum=0.05, maximum=0.99, read_only=True),
    ParamSpec('depth_zone_min_fraction', 0.2,
              "A depth person is in a zone when at least this share of the points seen of them "
              'is (the zones of depth_config, the most protected first): low, a person reaching '
              'in counts as inside; 0.5, their body must be.', minimum=0.05, maximum=1.0,
              read_only=True),
    ParamSpec('depth_person_zone', 'workspace',
              'Zone of depth_config in which a person is evidence of human_enters_workspace; '
              'people in the other zones (the approach lane) are logged with their distance to '
              'the robot and raise nothing.', read_only=True),
    ParamSpec('depth_confirms_colour', True,
              "While a camera's depth is healthy, a person the colour path of that camera raises "
              '(colour blob, YOLO box or both) counts only where a depth cluster of a '
              "person's size in depth_person_zone lies at the same place in that camera's image; "
              'depth alone still raises a person. A camera without usable depth keeps its colour '
              'path as it is. false: colour persons count without depth.', read_only=True),
    ParamSpec('depth_confirm_min_overlap', 0.5,
              "Share of a colour person's image region that must lie inside a depth cluster "
              '(projected into the image) for depth to confirm it (depth_confirms_colour).',
              minimum=0.05, maximum=1.0, read_only=True),
    ParamSpec('depth_object_hazard', '',
              'Hazard an unknown object in the swept volume is evidence of (e.g. '
              "robot_manipulation_object_collision); empty: such objects are logged only.",
              read_only=True),
)
