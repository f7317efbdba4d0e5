// Device listing and choice: every spec form, on made-up device lists (to cover machines with
// GPUs) and on this machine's real devices.
#include "cl/device.h"

#include "cl_test_support.h"
#include "util/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using ::testing::HasSubstr;

namespace luz {
namespace {

DeviceInfo made_up(unsigned index, std::string name, std::string type, std::string platform) {
    DeviceInfo d;
    d.index = index;
    d.name = std::move(name);
    d.type = std::move(type);
    d.platform_name = std::move(platform);
    return d;
}

// A CPU first, then two GPUs on another platform, then an accelerator.
std::vector<DeviceInfo> machine() {
    return {made_up(0, "pthread-skylake-avx512", "cpu", "Portable Computing Language"),
            made_up(1, "NVIDIA H100 80GB HBM3", "gpu", "NVIDIA CUDA"),
            made_up(2, "NVIDIA GeForce RTX 4090", "gpu", "NVIDIA CUDA"),
            made_up(3, "Intel FPGA Emulation Device", "accelerator", "Intel(R) FPGA Emulation Platform")};
}

std::string user_error_of(const std::vector<DeviceInfo>& devices, const std::string& spec) {
    try {
        choose_device_among(devices, spec);
    } catch (const UserError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ChooseDevice, EmptySpecPrefersTheFirstGpu) {
    EXPECT_EQ(choose_device_among(machine(), "").index, 1u);
    EXPECT_EQ(choose_device_among(machine(), "  ").index, 1u);
}

TEST(ChooseDevice, EmptySpecWithoutGpuTakesTheFirstDevice) {
    std::vector<DeviceInfo> no_gpu = {machine()[3], machine()[0]};
    EXPECT_EQ(choose_device_among(no_gpu, "").index, 3u);
}

TEST(ChooseDevice, TypeWords) {
    EXPECT_EQ(choose_device_among(machine(), "cpu").index, 0u);
    EXPECT_EQ(choose_device_among(machine(), "gpu").index, 1u);
    EXPECT_EQ(choose_device_among(machine(), "GPU").index, 1u);
    EXPECT_EQ(choose_device_among(machine(), "accelerator").index, 3u);
}

TEST(ChooseDevice, MissingTypeIsAUserError) {
    const std::vector<DeviceInfo> cpu_only = {machine()[0]};
    const std::string e = user_error_of(cpu_only, "gpu");
    EXPECT_THAT(e, HasSubstr("no OpenCL device matches \"gpu\""));
    EXPECT_THAT(e, HasSubstr("0 pthread-skylake-avx512 [cpu]"));
}

TEST(ChooseDevice, Index) {
    EXPECT_EQ(choose_device_among(machine(), "0").name, "pthread-skylake-avx512");
    EXPECT_EQ(choose_device_among(machine(), "2").name, "NVIDIA GeForce RTX 4090");
    EXPECT_EQ(choose_device_among(machine(), "3").type, "accelerator");
}

TEST(ChooseDevice, IndexOutOfRangeIsAUserError) {
    EXPECT_THAT(user_error_of(machine(), "4"), HasSubstr("no OpenCL device matches \"4\""));
    EXPECT_THAT(user_error_of(machine(), "99999999999999999999"), HasSubstr("\"99999999999999999999\""));
}

TEST(ChooseDevice, NameSubstringCaseInsensitive) {
    EXPECT_EQ(choose_device_among(machine(), "rtx").index, 2u);
    EXPECT_EQ(choose_device_among(machine(), "H100").index, 1u);
    EXPECT_EQ(choose_device_among(machine(), "nvidia").index, 1u);  // the first that matches
    EXPECT_EQ(choose_device_among(machine(), "SKYLAKE").index, 0u);
}

TEST(ChooseDevice, PlatformNameSubstring) {
    EXPECT_EQ(choose_device_among(machine(), "portable").index, 0u);
    EXPECT_EQ(choose_device_among(machine(), "cuda").index, 1u);
    EXPECT_EQ(choose_device_among(machine(), "fpga emulation platform").index, 3u);
}

TEST(ChooseDevice, UnknownSpecNamesItAndListsTheDevices) {
    const std::string e = user_error_of(machine(), "foo");
    EXPECT_EQ(
        e,
        "no OpenCL device matches \"foo\" (devices: 0 pthread-skylake-avx512 [cpu], 1 NVIDIA H100 80GB HBM3 [gpu], "
        "2 NVIDIA GeForce RTX 4090 [gpu], 3 Intel FPGA Emulation Device [accelerator])");
}

TEST(ChooseDevice, NoDevicesAtAll) {
    EXPECT_THAT(user_error_of({}, ""), HasSubstr("no OpenCL device found"));
    EXPECT_THAT(user_error_of({}, "gpu"), HasSubstr("no OpenCL device matches \"gpu\" (devices: none)"));
}

// The real machine: PoCL is always there in CI.
std::vector<unsigned> indices(const std::vector<DeviceInfo>& devices) {
    std::vector<unsigned> out;
    for (const DeviceInfo& d : devices) out.push_back(d.index);
    return out;
}

std::string list_error_of(const std::vector<DeviceInfo>& devices, const std::string& spec) {
    try {
        choose_devices_among(devices, spec);
    } catch (const UserError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ChooseDevices, AllIsEveryDeviceInOrder) {
    EXPECT_EQ(indices(choose_devices_among(machine(), "all")), (std::vector<unsigned>{0, 1, 2, 3}));
    EXPECT_EQ(indices(choose_devices_among(machine(), " ALL ")), (std::vector<unsigned>{0, 1, 2, 3}));
}

TEST(ChooseDevices, ListOfEveryFormInTheOrderNamed) {
    EXPECT_EQ(indices(choose_devices_among(machine(), "2,0")), (std::vector<unsigned>{2, 0}));
    EXPECT_EQ(indices(choose_devices_among(machine(), "gpu,cpu")), (std::vector<unsigned>{1, 0}));
    EXPECT_EQ(indices(choose_devices_among(machine(), "rtx, fpga")), (std::vector<unsigned>{2, 3}));
}

TEST(ChooseDevices, SingleSpecIsTheOneDeviceChooseDeviceGives) {
    EXPECT_EQ(indices(choose_devices_among(machine(), "")), (std::vector<unsigned>{1}));
    EXPECT_EQ(indices(choose_devices_among(machine(), "cpu")), (std::vector<unsigned>{0}));
}

TEST(ChooseDevices, ADeviceNamedTwiceIsUsedOnce) {
    EXPECT_EQ(indices(choose_devices_among(machine(), "1,gpu,h100,0")), (std::vector<unsigned>{1, 0}));
}

TEST(ChooseDevices, AMissingDeviceInTheListNamesItAndListsTheDevices) {
    const std::string e = list_error_of(machine(), "0,7");
    EXPECT_THAT(e, HasSubstr("no OpenCL device matches \"7\""));
    EXPECT_THAT(e, HasSubstr("0 pthread-skylake-avx512 [cpu], 1 NVIDIA H100 80GB HBM3 [gpu]"));
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
}

TEST(ChooseDevices, AnEmptyEntryIsAUserError) {
    EXPECT_THAT(list_error_of(machine(), "0,,1"), HasSubstr("empty entry in the device list \"0,,1\""));
    EXPECT_THAT(list_error_of(machine(), "0,"), HasSubstr("empty entry"));
}

TEST(ChooseDevices, AllWithoutDevicesIsAUserError) {
    EXPECT_THAT(list_error_of({}, "all"), HasSubstr("no OpenCL device found"));
}

TEST(ChooseDevice, AListWhereOneDeviceIsUsedSaysSo) {
    EXPECT_THAT(user_error_of(machine(), "0,1"), HasSubstr("names several devices; this uses one"));
    EXPECT_THAT(user_error_of(machine(), "all"), HasSubstr("names several devices"));
}

TEST(ListDevices, FindsAtLeastOneDeviceWithItsProperties) {
    const std::vector<DeviceInfo> devices = list_devices();
    ASSERT_FALSE(devices.empty()) << "no OpenCL device: PoCL should be installed (scripts/install-deps.sh)";
    for (std::size_t i = 0; i < devices.size(); ++i) {
        const DeviceInfo& d = devices[i];
        EXPECT_EQ(d.index, i);
        EXPECT_FALSE(d.name.empty());
        EXPECT_FALSE(d.platform_name.empty());
        EXPECT_THAT(d.opencl_c_version, HasSubstr("OpenCL C"));
        EXPECT_THAT(d.device_version, HasSubstr("OpenCL"));
        EXPECT_FALSE(d.driver_version.empty());
        EXPECT_GT(d.compute_units, 0u);
        EXPECT_GT(d.global_memory, 0u);
        EXPECT_GT(d.max_allocation, 0u);
        EXPECT_LE(d.max_allocation, d.global_memory);
        EXPECT_GT(d.max_work_group_size, 0u);
        EXPECT_NE(d.device, nullptr);
        EXPECT_NE(d.platform, nullptr);
        EXPECT_TRUE(d.type == "cpu" || d.type == "gpu" || d.type == "accelerator" || d.type == "custom" ||
                    d.type == "other");
    }
}

TEST(ListDevices, FindsPocl) {
    const std::vector<DeviceInfo> devices = list_devices();
    const bool pocl = std::any_of(devices.begin(), devices.end(),
                                  [](const DeviceInfo& d) { return d.platform_name == "Portable Computing Language"; });
    EXPECT_TRUE(pocl) << describe_devices(devices);
}

TEST(ChooseDeviceEnv, EveryFormOnTheRealDevices) {
    test::ScopedEnv env("LUZ_DEVICE", std::nullopt);
    const std::vector<DeviceInfo> devices = list_devices();
    ASSERT_FALSE(devices.empty());
    const DeviceInfo& last = devices.back();
    EXPECT_EQ(choose_device(std::to_string(last.index)).device, last.device);
    EXPECT_EQ(choose_device(last.type).type, last.type);
    EXPECT_THAT(choose_device(last.name).name, HasSubstr(last.name));
    EXPECT_FALSE(choose_device("").name.empty());
}

TEST(ChooseDeviceEnv, EnvironmentVariableWhenTheSpecIsEmpty) {
    const std::vector<DeviceInfo> devices = list_devices();
    ASSERT_FALSE(devices.empty());
    const DeviceInfo& last = devices.back();
    test::ScopedEnv env("LUZ_DEVICE", std::to_string(last.index));
    EXPECT_EQ(choose_device("").device, last.device);
    // --device wins over LUZ_DEVICE.
    EXPECT_EQ(choose_device("0").device, devices.front().device);
}

TEST(ChooseDeviceEnv, UnknownEnvironmentSpecSaysWhereItCameFrom) {
    test::ScopedEnv env("LUZ_DEVICE", "no-such-device-anywhere");
    try {
        choose_device("");
        ADD_FAILURE() << "no throw";
    } catch (const UserError& e) {
        const std::string what = e.what();
        EXPECT_THAT(what, HasSubstr("no OpenCL device matches \"no-such-device-anywhere\" (from LUZ_DEVICE)"));
        EXPECT_THAT(what, HasSubstr("(devices: 0 "));
        EXPECT_EQ(what.find('\n'), std::string::npos);
    }
}

TEST(ChooseDeviceEnv, UnknownFlagSpecIsAOneLineUserError) {
    test::ScopedEnv env("LUZ_DEVICE", std::nullopt);
    try {
        choose_device("foo");
        ADD_FAILURE() << "no throw";
    } catch (const UserError& e) {
        const std::string what = e.what();
        EXPECT_TRUE(what.starts_with("no OpenCL device matches \"foo\" (devices: 0 ")) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos);
    }
}

TEST(FormatDeviceTable, ShowsWhatLuzDevicesPromises) {
    DeviceInfo d = made_up(1, "NVIDIA H100 80GB HBM3", "gpu", "NVIDIA CUDA");
    d.vendor = "NVIDIA Corporation";
    d.compute_units = 132;
    d.global_memory = 85ull << 30;
    d.max_allocation = 21ull << 30;
    d.opencl_c_version = "OpenCL C 1.2 ";
    d.driver_version = "550.54.15";
    d.device_version = "OpenCL 3.0 CUDA";
    const std::string t = format_device_table({made_up(0, "pthread-x", "cpu", "PoCL"), d});
    EXPECT_THAT(t, HasSubstr("[0] pthread-x"));
    EXPECT_THAT(t, HasSubstr("[1] NVIDIA H100 80GB HBM3"));
    EXPECT_THAT(t, HasSubstr("NVIDIA Corporation"));
    EXPECT_THAT(t, HasSubstr("gpu"));
    EXPECT_THAT(t, HasSubstr("132"));
    EXPECT_THAT(t, HasSubstr("85.0 GiB"));
    EXPECT_THAT(t, HasSubstr("21.0 GiB"));
    EXPECT_THAT(t, HasSubstr("OpenCL C 1.2"));
    EXPECT_THAT(t, HasSubstr("550.54.15"));
    EXPECT_THAT(t, HasSubstr("NVIDIA CUDA"));
}

TEST(FormatDeviceTable, RealDevicesAndNone) {
    const std::vector<DeviceInfo> devices = list_devices();
    const std::string t = format_device_table(devices);
    for (const DeviceInfo& d : devices) EXPECT_THAT(t, HasSubstr(d.name));
    EXPECT_THAT(format_device_table({}), HasSubstr("no OpenCL devices"));
}

}  // namespace
}  // namespace luz
