// What every host stage test needs: a SceneData over a DeviceScene's arrays, as LUZ_SCENE_INIT
// makes it from kernel arguments, and a ray. Included inside each test file's namespace after
// the stages (each file compiles them with gates of its own, in a namespace of its own): no
// include guard, on purpose.
inline SceneData scene_data(const luz::DeviceScene& d) {
    SceneData s;
    s.g = d.globals;
#define LUZ_SCENE_ARRAY(type, name, what) s.name = d.name.data();
    LUZ_SCENE_ARRAYS(LUZ_SCENE_ARRAY)
#undef LUZ_SCENE_ARRAY
    return s;
}

// A ray over (0, tmax) for pixel (0, 0), leaving no surface.
inline Ray ray(float3 o, float3 d, float tmax = INFINITY) {
    Ray r;
    r.o = o;
    r.d = d;
    r.tmin = 0.0f;
    r.tmax = tmax;
    r.px = r.py = 0;
    ray_leaves_nothing(&r);
    return r;
}
