// Helpers of the host stage tests, included inside each test file's namespace after the stages
// (test_stages_host.cpp compiles them with the feature gates on, test_stages_off.cpp off, each in
// a namespace of its own): no include guard, on purpose.

// A SceneData over a DeviceScene's arrays, as LUZ_SCENE_INIT makes it from kernel arguments.
inline SceneData scene_data(const luz::DeviceScene& d) {
    SceneData s;
    s.g = d.globals;
#define LUZ_SCENE_ARRAY(type, name, what) s.name = d.name.data();
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
    return s;
}

// A ray over (0, ∞) for pixel (0, 0), leaving no surface.
inline Ray ray(float3 o, float3 d) {
    Ray r;
    r.o = o;
    r.d = d;
    r.tmin = 0.0f;
    r.tmax = INFINITY;
    r.px = r.py = 0;
    ray_leaves_nothing(&r);
    return r;
}
